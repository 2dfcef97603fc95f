#pragma once
// Piston damper with an adhesive micro-powder (ch. 4 §IV.C, Figs 4.7-4.10): one repeating unit
// of a piston, a square cell periodic along x and y, closed along z by two end walls (plane
// walls at z = 0 and z = H). Half way up, a disc of wall particles with a hole in the middle
// oscillates along z, x(t) = A sin(2 pi f t) (the seed: 700 Hz), and forces the free adhesive
// particles through the hole; the force the disc feels over a cycle traces a loop whose area is
// the energy dissipated per cycle (Fig 4.9, observe/cycle_work.hpp).
//
//   std::mt19937_64 random(seed);
//   auto [store, cell] = piston_damper_layout(PistonDamperGeometry{}, random);
//   auto sim = make_piston_damper<Model>(std::move(store), cell, table, config, skin,
//                                       amplitude, frequency);
//   per step: disc_position(sim), disc_force(sim)
//
// The seed gives neither the cell's size, the hole's nor the amplitude; the defaults below are
// ours: a 1 mm x 1 mm cell of 10 x 10 wall particles of 100 um (the radius of the seed's
// Couette walls, §IV.A), a hole of 0.25 mm clear radius, two chambers of 0.5 mm, free
// particles of the seed's size (R = 40 um, Table 4.1; monodisperse).
// Disc: one layer of touching wall particles on the square grid of the cell, centres at
// z = H / 2, without those whose centre lies within hole_radius + r_w of the cell's axis, so the
// hole's clear radius (nearest disc-particle surface to the axis) is >= hole_radius.
// Free particles: solid fraction phi = N (pi d^3 / 6) / V_free, V_free = L^2 H - the disc
// particles' volume; placed at random among the sites of a face-centred lattice (nearest
// neighbours 1.001 d apart, stretched along x and y to fit the period) that fill the two
// chambers, so phi up to about 0.5-0.58 (by cell size) starts without overlaps (random
// insertion jams near 0.3); a larger phi is refused with the reachable range. Types: free particles
// 0, wall (disc and end walls) 1. The disc is wall group 0.
#include "asperity/core/error.hpp"
#include "asperity/dem/boundary/periodic.hpp"
#include "asperity/dem/integrate/velocity_verlet.hpp"
#include "asperity/dem/neighbour/verlet_list.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/simulation/simulation.hpp"
#include "asperity/dem/wall/plane_wall.hpp"
#include "asperity/dem/wall/wall_group.hpp"
#include "asperity/dem/wall/wall_group_oscillation.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace asperity::dem::scenario {

/// Geometry and fill of the unit (our defaults where the seed gives none; see above).
struct PistonDamperGeometry {
    double wall_diameter = 100e-6;    ///< d_w [m] of the disc's wall particles, > 0
    std::size_t cell_width = 10;      ///< wall particles per side: L = cell_width d_w, >= 3
    double hole_radius = 250e-6;      ///< least clear radius of the hole [m], > d
    double chamber_height = 500e-6;   ///< h [m] from each disc face to its end wall
    double particle_diameter = 80e-6; ///< d [m] of the free particles (Table 4.1: 2 x 40 um)
    double density = 2700.0;          ///< [kg/m^3] of all particles (Table 4.1)
    double solid_fraction = 0.45;     ///< phi of the free particles in V_free, (0, 0.6]
};

/// Where the unit's parts are.
struct PistonDamperCell {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); ///< box [m]; x, y periodic, z from 0 to H
    double disc_z = 0.0;            ///< z [m] of the disc particles' centres at rest (H / 2)
    double hole_clear_radius = 0.0; ///< nearest disc-particle surface to the axis [m]
    double disc_area = 0.0;         ///< L^2 - pi hole_clear_radius^2 [m^2]
    double free_volume = 0.0;       ///< V_free [m^3]
    double solid_fraction = 0.0;    ///< phi of the N placed particles [-]
    std::size_t disc_particles = 0; ///< wall particles of the disc
    std::size_t free_particles = 0; ///< N
    std::size_t lattice_sites = 0;  ///< FCC sites available in the chambers
    static constexpr std::int32_t disc_group = 0;
    static constexpr std::uint32_t particle_type = 0, wall_type = 1;
};

namespace detail {
/// Sites of a face-centred lattice (nearest neighbours >= spacing apart) for spheres of
/// diameter < spacing between z_lo and z_hi (centres >= spacing / 2 from both), periodic along
/// x and y with period `side`: square layers of side a_x = side / n >= sqrt 2 spacing with a
/// centred site, alternate layers shifted by (a_x / 2, 0), layers dz = sqrt(spacing^2 - a_x^2/4)
/// apart (the FCC's a / 2 when a_x = sqrt 2 spacing; closer when a_x is stretched to fit).
inline void fcc_sites(double side, double z_lo, double z_hi, double spacing,
                      std::vector<Vec3>& out) {
    const auto n = static_cast<std::size_t>(std::floor(side / (std::numbers::sqrt2 * spacing)));
    if (n == 0 || z_hi - z_lo < spacing)
        return;
    const double ax = side / static_cast<double>(n);
    const double dz = std::sqrt(std::max(spacing * spacing - 0.25 * ax * ax, 0.0));
    const auto layers =
        dz > 0.0 ? static_cast<std::size_t>(std::floor((z_hi - z_lo - spacing) / dz)) + 1 : 1;
    for (std::size_t l = 0; l < layers; ++l) {
        const double z = z_lo + 0.5 * spacing + dz * static_cast<double>(l);
        const double shift = l % 2 == 0 ? 0.0 : 0.5;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) {
                const double x = static_cast<double>(i), y = static_cast<double>(j);
                out.emplace_back((x + shift) * ax, y * ax, z);
                out.emplace_back((x + 0.5 - shift) * ax, (y + 0.5) * ax, z);
            }
    }
}
} // namespace detail

/// Throws InvalidParameter (parameter, value, valid range) for a unit that cannot work.
inline void validate(const PistonDamperGeometry& g) {
    check::positive("wall_diameter", g.wall_diameter, "m");
    check::positive("particle_diameter", g.particle_diameter, "m");
    check::positive("density", g.density, "kg/m^3");
    check::in_range("solid_fraction", g.solid_fraction, 1e-6, 0.6);
    check::at_least("cell_width", static_cast<double>(g.cell_width), 3.0, "3 wall particles");
    const double side = static_cast<double>(g.cell_width) * g.wall_diameter;
    const double d = g.particle_diameter;
    check::in_range("hole_radius", g.hole_radius, d, 0.5 * side - g.wall_diameter);
    check::at_least("chamber_height", g.chamber_height, 3.0 * d, "3 particle_diameter");
    const double gap = (std::numbers::sqrt2 - 1.0) * g.wall_diameter;
    if (!(d > gap))
        throw InvalidParameter("particle_diameter", d,
                               "(" + std::to_string(gap) +
                                   ", inf) m: larger than the gaps of the disc's square grid, "
                                   "(sqrt 2 - 1) wall_diameter");
}

/// The particles of the unit (disc particles first, row by row along x; then the free
/// particles) and its layout. Draws the free particles' lattice sites from `random`.
[[nodiscard]] inline std::pair<ParticleStore, PistonDamperCell>
piston_damper_layout(const PistonDamperGeometry& g, std::mt19937_64& random) {
    validate(g);
    const double dw = g.wall_diameter, rw = 0.5 * dw, d = g.particle_diameter;
    const double side = static_cast<double>(g.cell_width) * dw;
    const double height = 2.0 * g.chamber_height + dw;
    PistonDamperCell cell;
    cell.lo = Vec3::Zero();
    cell.hi = Vec3(side, side, height);
    cell.disc_z = 0.5 * height;
    const Vec3 axis(0.5 * side, 0.5 * side, 0.0);

    ParticleStore store;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < g.cell_width; ++j)
        for (std::size_t i = 0; i < g.cell_width; ++i) {
            const Vec3 p((static_cast<double>(i) + 0.5) * dw, (static_cast<double>(j) + 0.5) * dw,
                         cell.disc_z);
            const double rho = (p - axis).head<2>().norm();
            if (rho < g.hole_radius + rw)
                continue;
            nearest = std::min(nearest, rho - rw);
            ParticleSpec s;
            s.radius = rw;
            s.density = g.density;
            s.type = PistonDamperCell::wall_type;
            s.position = p;
            s.motion = Motion::prescribed;
            s.group = PistonDamperCell::disc_group;
            store.add(s);
            ++cell.disc_particles;
        }
    cell.hole_clear_radius = nearest;
    cell.disc_area = side * side - std::numbers::pi * nearest * nearest;
    const double particle_volume = std::numbers::pi / 6.0 * d * d * d;
    cell.free_volume = side * side * height - static_cast<double>(cell.disc_particles) *
                                                  std::numbers::pi / 6.0 * dw * dw * dw;
    const auto count = static_cast<std::size_t>(
        std::llround(g.solid_fraction * cell.free_volume / particle_volume));

    std::vector<Vec3> sites;
    const double spacing = 1.001 * d, r = 0.5 * d;
    detail::fcc_sites(side, 0.0, g.chamber_height, spacing, sites);
    detail::fcc_sites(side, g.chamber_height + dw, height, spacing, sites);
    cell.lattice_sites = sites.size();
    if (count > sites.size() || count == 0)
        throw InvalidParameter("solid_fraction", g.solid_fraction,
                               "[" + std::to_string(0.5 * particle_volume / cell.free_volume) +
                                   ", " +
                                   std::to_string(static_cast<double>(sites.size()) *
                                                  particle_volume / cell.free_volume) +
                                   "]: at least one particle and no more than the " +
                                   std::to_string(sites.size()) + " lattice sites of the chambers");
    std::shuffle(sites.begin(), sites.end(), random);
    sites.resize(count);
    for (const Vec3& site : sites) {
        ParticleSpec s;
        s.radius = r;
        s.density = g.density;
        s.type = PistonDamperCell::particle_type;
        s.position = site;
        store.add(s);
    }
    cell.free_particles = count;
    cell.solid_fraction = static_cast<double>(count) * particle_volume / cell.free_volume;
    return {std::move(store), cell};
}

template <class Model>
using PistonDamperSimulation =
    Simulation<Model, VerletList, VelocityVerlet<>, Periodic<Axis::x, Axis::y>, PlaneWall,
               PlaneWall, WallGroup<WallGroupOscillation>>;

/// The unit's simulation. table: two types (PistonDamperCell::particle_type, wall_type); skin
/// [m] of the Verlet list, >= 0; amplitude A [m] of the disc, [0, chamber height - 2 d] (the
/// disc must not squeeze a particle against an end wall); frequency f [Hz] > 0 (the seed: 700).
template <class Model>
[[nodiscard]] PistonDamperSimulation<Model>
make_piston_damper(ParticleStore particles, const PistonDamperCell& cell,
                   TypePairTable<typename Model::params> table, const SimulationConfig& config,
                   double skin, double amplitude, double frequency) {
    check::non_negative("skin", skin, "m");
    double d = 0.0, dw = 0.0;
    for (ParticleStore::Index i = 0; i < particles.owned_count(); ++i)
        (particles.is_free(i) ? d : dw) =
            std::max(particles.is_free(i) ? d : dw, 2.0 * particles.radius(i));
    const double chamber = cell.disc_z - 0.5 * dw;
    check::in_range("amplitude", amplitude, 0.0, chamber - 2.0 * d);
    const double top = cell.hi.z();
    return PistonDamperSimulation<Model>(
        std::move(particles), std::move(table), config,
        Periodic<Axis::x, Axis::y>(cell.lo, cell.hi), VerletList(skin),
        PlaneWall(Vec3::Zero(), Vec3::UnitZ(), PistonDamperCell::wall_type),
        PlaneWall(Vec3(0.0, 0.0, top), -Vec3::UnitZ(), PistonDamperCell::wall_type),
        WallGroup<WallGroupOscillation>(PistonDamperCell::disc_group,
                                        WallGroupOscillation(Vec3::UnitZ(), amplitude, frequency)));
}

/// Displacement x [m] of the disc along z from its rest position now.
template <class Model>
[[nodiscard]] double disc_position(const PistonDamperSimulation<Model>& sim) {
    return sim.template wall<2>().motion().pose().displacement.z();
}

/// Force along z [N] the particles exert on the disc at the last force evaluation. The drive
/// force of the loop (observe::CycleWork) is its negative.
template <class Model>
[[nodiscard]] double disc_force(const PistonDamperSimulation<Model>& sim) {
    return sim.wall_load(2).force.z();
}

} // namespace asperity::dem::scenario
