#pragma once
// The bodies of the fuzz targets (fuzz/NAME_fuzz.cpp), shared with the ctest replay of the
// inputs the fuzzer once crashed on (tests/io_regressions_test.cpp). Each writes its input to a
// temporary file, reads it with one asperity reader and accepts the reader's refusal only as a
// clean asperity error (FileError, InvalidParameter); anything else escapes: an uncaught
// exception or a sanitizer report is a crash for libFuzzer and a failure for the replay.
//
// The checkpoints carry checksums, which a random mutation almost always breaks, so that a
// fuzzer would only ever reach the checksum test. Unless a file is sealed already, the checkpoint
// harnesses therefore re-seal three inputs in four (fresh section and file checksums over the
// documented layout, core/section_file.hpp); the fourth is read as it is.
#include "asperity/core/error.hpp"
#include "asperity/core/section_file.hpp"
#include "asperity/dem/contact.hpp"
#include "asperity/dem/engine.hpp"
#include "asperity/dem/io/checkpoint.hpp"
#include "asperity/dem/io/lammps_data_reader.hpp"
#include "asperity/dem/io/stl_reader.hpp"
#include "asperity/dem/wall/plane_wall.hpp"
#include "asperity/mc.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <span>
#include <string>
#include <unistd.h>
#include <vector>

namespace asperity::fuzz {

/// A temporary file holding `bytes`, removed again on destruction.
class TemporaryFile {
public:
    TemporaryFile(std::span<const char> bytes, const std::string& suffix)
        : path_(std::filesystem::temp_directory_path() /
                ("asperity_fuzz_" + std::to_string(::getpid()) + suffix)) {
        std::ofstream(path_, std::ios::binary)
            .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    }
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile() {
        std::error_code ignored;
        std::filesystem::remove(path_, ignored);
    }
    [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

private:
    std::filesystem::path path_;
};

/// Runs `read`; a clean asperity refusal is a pass.
template <class Read>
void expect_clean(Read&& read) {
    try {
        read();
    } catch (const FileError&) {
    } catch (const InvalidParameter&) {
    }
}

namespace detail {
template <class T>
T load(const std::vector<char>& b, std::size_t at) {
    T v;
    std::memcpy(&v, b.data() + at, sizeof(T));
    return v;
}
template <class T>
void store(std::vector<char>& b, std::size_t at, const T& v) {
    std::memcpy(b.data() + at, &v, sizeof(T));
}
} // namespace detail

/// The input with fresh checksums where it has a section file's frame (see the file comment).
[[nodiscard]] inline std::vector<char> sealed(std::span<const char> input,
                                              const SectionFormat& format) {
    std::vector<char> b(input.begin(), input.end());
    constexpr std::size_t header = 8 + 4 + 4 + 8;
    if (b.size() < header + 8)
        return b;
    const std::size_t end = b.size() - 8;
    if (detail::load<std::uint64_t>(b, end) == fnv1a64(std::span<const char>(b.data(), end)))
        return b; // sealed already
    if ((fnv1a64(input) & 3U) == 0)
        return b; // read as it is
    detail::store(b, 16, static_cast<std::uint64_t>(end - header));
    const std::size_t trailer = format.section_checksums ? 8 : 0;
    for (std::size_t at = header; end - at >= 12;) {
        const auto length = detail::load<std::uint64_t>(b, at + 4);
        if (length > end - at - 12 || end - at - 12 - length < trailer)
            break;
        if (trailer != 0)
            detail::store(b, at + 12 + length,
                          fnv1a64(std::span<const char>(b.data() + at + 12, length)));
        at += 12 + length + trailer;
    }
    detail::store(b, end, fnv1a64(std::span<const char>(b.data(), end)));
    return b;
}

/// LAMMPS data file (atom style sphere), then its atoms into a particle store.
inline void lammps_data(std::span<const char> input) {
    const TemporaryFile file(input, ".data");
    expect_clean([&] {
        const dem::io::LammpsData data = dem::io::read_lammps_data(file.path());
        dem::ParticleStore store;
        (void)data.add_to(store);
    });
}

/// STL file, ASCII or binary, at a scale of 1 mm per unit.
inline void stl(std::span<const char> input) {
    const TemporaryFile file(input, ".stl");
    expect_clean([&] { (void)dem::io::read_stl(file.path(), 1e-3); });
}

/// The Simulation whose checkpoints the DEM target reads (a small one: all pairs, one floor).
using DemModel = dem::Contact<dem::Hertz, dem::Viscoelastic, dem::HistorySpring>;
using DemSimulation =
    dem::Simulation<DemModel, dem::AllPairs, dem::VelocityVerlet<>, dem::Open, dem::PlaneWall>;
[[nodiscard]] inline TypePairTable<DemModel::params> dem_pair_table() {
    DemModel::params p;
    p.normal = dem::Hertz::from_modulus(1e8);
    p.damping = dem::Viscoelastic::from_coefficient(20.0);
    p.tangential = dem::HistorySpring::from_stiffness(300.0, 0.5);
    TypePairTable<DemModel::params> table(2); // 0: spheres, 1: the floor
    table.set(0, 0, p);
    table.set(0, 1, p);
    table.set(1, 1, p);
    return table;
}
[[nodiscard]] inline dem::SimulationConfig dem_config() {
    dem::SimulationConfig c;
    c.time_step = 1e-6;
    c.gravity = Vec3(0, 0, -9.81);
    c.time_step_check.override_check = true;
    c.warnings = nullptr;
    return c;
}
[[nodiscard]] inline DemSimulation dem_simulation(dem::ParticleStore particles) {
    return DemSimulation(std::move(particles), dem_pair_table(), dem_config(), dem::Open{},
                         dem::AllPairs{}, dem::PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 1));
}

/// DEM checkpoint: its particles, then (when they make a Simulation) the restart into it.
inline void dem_checkpoint(std::span<const char> input) {
    const std::vector<char> bytes = sealed(input, dem::io::checkpoint_format);
    const TemporaryFile file(bytes, ".ckpt");
    expect_clean([&] {
        dem::ParticleStore particles = dem::io::load_checkpoint_particles(file.path());
        if (particles.owned_count() > 64)
            return; // the restart below checks all pairs
        DemSimulation sim = [&] {
            try {
                return dem_simulation(std::move(particles));
            } catch (const SimulationUnstable&) { // particles no Simulation starts from
                throw InvalidParameter("fuzzed particles", 0.0, "a stable start");
            }
        }();
        std::mt19937_64 rng;
        dem::io::restore_checkpoint(file.path(), sim, &rng);
    });
}

/// The sampler whose checkpoints the MC target reads: ethane in a periodic box of 30 Å.
using McMoves = mc::MoveSet<mc::CbmcInsertion, mc::CbmcDeletion, mc::Translation>;
[[nodiscard]] inline auto mc_sampler() {
    mc::ForceField ff = mc::alkane_graphite_force_field();
    const std::size_t id = ff.add_species(mc::n_alkane(ff, "ethane"));
    return mc::Sampler(
        mc::GrandCanonical(300.0, 2.0e5),
        McMoves({0.4, 0.4, 0.2}, mc::CbmcInsertion(4, 200), mc::CbmcDeletion(4, 200),
                mc::Translation{}),
        mc::SingleSpecies<mc::NoWalls>(
            mc::System<mc::NoWalls>(ff, mc::PeriodicBox::cubic(30.0), mc::NoWalls{}), id),
        7);
}

/// MC checkpoint, loaded into a copy of mc_sampler().
inline void mc_checkpoint(std::span<const char> input) {
    static const auto prototype = mc_sampler();
    const std::vector<char> bytes = sealed(input, mc::io::checkpoint_format);
    const TemporaryFile file(bytes, ".mcck");
    auto sampler = prototype;
    expect_clean([&] { mc::io::load_checkpoint(sampler, file.path()); });
}

} // namespace asperity::fuzz
