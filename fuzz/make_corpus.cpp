// Writes the seed corpus of the fuzz targets: small valid files for each reader, into
// DIR/lammps_data, DIR/stl, DIR/dem_checkpoint and DIR/mc_checkpoint (scripts/fuzz.sh; the
// committed fuzz/corpus/ was made by it). Usage: make_corpus DIR
#include "harness.hpp"

#include "asperity/dem/io/lammps_data_writer.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>

using namespace asperity;
namespace fs = std::filesystem;

namespace {

void lammps_data(const fs::path& dir) {
    dem::io::LammpsData data;
    data.hi = Vec3(4e-3, 4e-3, 8e-3);
    data.atom_types = 2;
    for (int k = 0; k < 3; ++k) {
        dem::io::LammpsAtom a;
        a.id = k + 1;
        a.type = 1 + k % 2;
        a.diameter = 1e-3;
        a.density = 7800;
        a.position = Vec3(1e-3 + 1e-3 * k, 2e-3, 1e-3 + 2e-3 * k);
        a.velocity = Vec3(0.1 * k, 0, -0.2);
        a.angular_velocity = Vec3(0, 3.0 * k, 0);
        data.atoms.push_back(a);
    }
    data.has_velocities = true;
    dem::io::write_lammps_data(dir / "velocities.data", data);
    data.has_velocities = false;
    data.has_images = true;
    data.atoms[1].image = Eigen::Vector3i(1, 0, -1);
    dem::io::write_lammps_data(dir / "images.data", data);
}

void stl(const fs::path& dir) {
    const float corners[2][3][3] = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}},
                                    {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
    std::ofstream ascii(dir / "square_ascii.stl");
    ascii << "solid square\n";
    for (const auto& facet : corners) {
        ascii << "  facet normal 0 0 1\n    outer loop\n";
        for (const auto& v : facet)
            ascii << "      vertex " << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
        ascii << "    endloop\n  endfacet\n";
    }
    ascii << "endsolid square\n";
    std::string binary(80, ' ');
    binary.replace(0, 6, "binary");
    const std::uint32_t count = 2;
    binary.append(reinterpret_cast<const char*>(&count), 4);
    for (const auto& facet : corners) {
        const float normal[3] = {0, 0, 1};
        binary.append(reinterpret_cast<const char*>(normal), 12);
        binary.append(reinterpret_cast<const char*>(facet), 36);
        binary.append(2, '\0');
    }
    std::ofstream(dir / "square_binary.stl", std::ios::binary) << binary;
}

void dem_checkpoint(const fs::path& dir) {
    dem::ParticleStore store;
    for (int k = 0; k < 4; ++k) {
        dem::ParticleSpec spec;
        spec.radius = 0.5e-3;
        spec.density = 2500;
        spec.position = Vec3(0.98e-3 * k, 0, 0.5e-3);
        spec.velocity = Vec3(0, 0, -0.1);
        store.add(spec);
    }
    auto sim = fuzz::dem_simulation(std::move(store));
    sim.run(200); // contacts with the floor and each other: histories in the file
    std::mt19937_64 rng(3);
    dem::io::save_checkpoint(dir / "four_spheres.ckpt", sim, &rng);
}

void mc_checkpoint(const fs::path& dir) {
    auto sampler = fuzz::mc_sampler();
    sampler.run(2000);
    mc::io::save_checkpoint(sampler, dir / "ethane.mcck");
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: make_corpus DIR\n";
        return 2;
    }
    const fs::path root = argv[1];
    for (const char* name : {"lammps_data", "stl", "dem_checkpoint", "mc_checkpoint"})
        fs::create_directories(root / name);
    lammps_data(root / "lammps_data");
    stl(root / "stl");
    dem_checkpoint(root / "dem_checkpoint");
    mc_checkpoint(root / "mc_checkpoint");
    return 0;
}
