#pragma once
// XYZ and PDB snapshots of a System's molecules (and optionally the graphite wall atoms), written
// to a temporary file that is renamed over the target only when complete; failures throw
// FileError. Coordinates in Å as stored (molecules unwrapped). XYZ names each site by its force
// field type ("CH3", "CH2"); PDB writes one residue per molecule (residue name = first three
// letters of the species name, upper case), element C for every united atom, and a CRYST1 box.
#include "asperity/core/atomic_file.hpp"
#include "asperity/core/error.hpp"
#include "asperity/core/vector.hpp"
#include "asperity/mc/geometry/graphite_slit.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace asperity::mc {

namespace detail {
// Through the library's one temp-then-rename writer (core/atomic_file.hpp).
template <class Write>
void write_atomically(const std::filesystem::path& path, Write&& write) {
    AtomicFile file(path);
    write(file.stream());
    file.commit();
}
} // namespace detail

/// Writes an XYZ frame of every site; with `slit`, also the carbons of both walls (name "C").
template <class S>
void write_xyz(const std::filesystem::path& path, const S& system, const std::string& comment = "",
               const GraphiteSlit* slit = nullptr) {
    detail::write_atomically(path, [&](std::ostream& out) {
        std::size_t count = 0;
        system.for_each_molecule([&](auto, std::span<const Vec3> p) { count += p.size(); });
        std::vector<Vec3> walls;
        if (slit) {
            walls = slit->atoms(Wall::bottom);
            const auto top = slit->atoms(Wall::top);
            walls.insert(walls.end(), top.begin(), top.end());
        }
        out << count + walls.size() << "\n" << comment << "\n";
        char line[128];
        system.for_each_molecule([&](auto m, std::span<const Vec3> p) {
            const auto& types = system.force_field().species(m.species).site_types;
            for (std::size_t k = 0; k < p.size(); ++k) {
                std::snprintf(line, sizeof line, "%s %.6f %.6f %.6f\n",
                              system.force_field().site_type(types[k]).name.c_str(), p[k].x(),
                              p[k].y(), p[k].z());
                out << line;
            }
        });
        for (const Vec3& r : walls) {
            std::snprintf(line, sizeof line, "C %.6f %.6f %.6f\n", r.x(), r.y(), r.z());
            out << line;
        }
    });
}

/// Writes a PDB model of every site (HETATM records, one residue per molecule, CRYST1 box).
template <class S>
void write_pdb(const std::filesystem::path& path, const S& system) {
    detail::write_atomically(path, [&](std::ostream& out) {
        char line[128];
        const Vec3& l = system.box().lengths_A();
        std::snprintf(line, sizeof line, "CRYST1%9.3f%9.3f%9.3f%7.2f%7.2f%7.2f P 1           1\n",
                      l.x(), l.y(), l.z(), 90.0, 90.0, 90.0);
        out << line;
        std::size_t serial = 0, residue = 0;
        system.for_each_molecule([&](auto m, std::span<const Vec3> p) {
            const auto& ff = system.force_field();
            std::string res = ff.species(m.species).name.substr(0, 3);
            for (char& ch : res)
                ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
            ++residue;
            for (std::size_t k = 0; k < p.size(); ++k) {
                ++serial;
                const std::string name = ff.site_type(ff.species(m.species).site_types[k]).name;
                std::snprintf(
                    line, sizeof line,
                    "HETATM%5zu %-4.4s %3.3s A%4zu    %8.3f%8.3f%8.3f  1.00  0.00           C\n",
                    serial % 100000, name.c_str(), res.c_str(), residue % 10000, p[k].x(), p[k].y(),
                    p[k].z());
                out << line;
            }
        });
        out << "END\n";
    });
}

} // namespace asperity::mc
