#pragma once
// A LAMMPS data file of `atom_style sphere` in memory (SI units, as LAMMPS `units si`):
//   Atoms # sphere:  atom-ID atom-type diameter density x y z [ix iy iz]
//   Velocities:      atom-ID vx vy vz wx wy wz   (w = angular velocity [rad/s])
// plus conversion to and from a ParticleStore and lateral replication (LAMMPS `replicate`).
// Read with read_lammps_data(), write with write_lammps_data().
#include "asperity/core/error.hpp"
#include "asperity/core/vector.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

namespace asperity::dem::io {

struct LammpsAtom {
    std::int64_t id = 0;          ///< LAMMPS atom-ID (>= 1)
    int type = 1;                 ///< LAMMPS atom type (>= 1); asperity type = type - 1
    double diameter = 0;          ///< [m]
    double density = 0;           ///< [kg/m^3]
    Vec3 position = Vec3::Zero(); ///< [m]
    Eigen::Vector3i image = Eigen::Vector3i::Zero(); ///< periodic image flags ix iy iz
    Vec3 velocity = Vec3::Zero();                    ///< [m/s]
    Vec3 angular_velocity = Vec3::Zero();            ///< [rad/s]
};

struct LammpsData {
    std::string title = "LAMMPS data file written by asperity";
    Vec3 lo = Vec3::Zero(); ///< xlo ylo zlo [m]
    Vec3 hi = Vec3::Zero(); ///< xhi yhi zhi [m]
    int atom_types = 1;
    std::vector<LammpsAtom> atoms;
    bool has_images = false;     ///< the Atoms lines carried image flags
    bool has_velocities = false; ///< a Velocities section was present

    /// Copies the box nx x ny x nz times (shifted by the box lengths), renumbering ids
    /// 1..N'; image flags are reset to 0 (positions are taken as given, wrapped or not).
    [[nodiscard]] LammpsData replicated(int nx, int ny, int nz) const {
        check::positive("nx", nx);
        check::positive("ny", ny);
        check::positive("nz", nz);
        LammpsData out = *this;
        out.atoms.clear();
        out.atoms.reserve(atoms.size() * static_cast<std::size_t>(nx) *
                          static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz));
        const Vec3 length = hi - lo;
        std::int64_t id = 1;
        for (int k = 0; k < nz; ++k)
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i)
                    for (LammpsAtom a : atoms) {
                        a.position += length.cwiseProduct(Vec3(i, j, k));
                        a.image.setZero();
                        a.id = id++;
                        out.atoms.push_back(a);
                    }
        out.hi = lo + length.cwiseProduct(Vec3(nx, ny, nz));
        return out;
    }

    /// Adds every atom to `store` as a free particle (radius d/2, mass from the density,
    /// type - 1), in file order; returns the index of the first one.
    ParticleStore::Index add_to(ParticleStore& store) const {
        const auto first = static_cast<ParticleStore::Index>(store.size());
        store.reserve(store.size() + atoms.size());
        for (const LammpsAtom& a : atoms) {
            ParticleSpec spec;
            spec.radius = 0.5 * a.diameter;
            spec.density = a.density;
            spec.type = static_cast<std::uint32_t>(a.type - 1);
            spec.position = a.position;
            spec.velocity = a.velocity;
            spec.angular_velocity = a.angular_velocity;
            store.add(spec);
        }
        return first;
    }

    /// The owned particles of `store` in index order, ids = store id + 1, density = m / V
    /// (so a store -> file -> store round trip reproduces m to the last bit or one ulp).
    [[nodiscard]] static LammpsData from(const ParticleStore& store, const Vec3& box_lo,
                                         const Vec3& box_hi) {
        LammpsData data;
        data.lo = box_lo;
        data.hi = box_hi;
        data.has_velocities = true;
        data.atom_types = 1;
        data.atoms.reserve(store.owned_count());
        for (ParticleStore::Index i = 0; i < store.owned_count(); ++i) {
            LammpsAtom a;
            const double r = store.radius(i);
            a.id = static_cast<std::int64_t>(store.id(i)) + 1;
            a.type = static_cast<int>(store.type(i)) + 1;
            a.diameter = 2.0 * r;
            a.density = store.mass(i) / (4.0 / 3.0 * std::numbers::pi * r * r * r);
            a.position = store.position(i);
            a.velocity = store.velocity(i);
            a.angular_velocity = store.angular_velocity(i);
            data.atom_types = std::max(data.atom_types, a.type);
            data.atoms.push_back(a);
        }
        return data;
    }
};

} // namespace asperity::dem::io
