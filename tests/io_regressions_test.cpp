// Replays every input the fuzzers once crashed on (fuzz/regressions/NAME/, NAME one of the
// fuzz targets of fuzz/harness.hpp) and the seed corpus (fuzz/corpus/NAME/) through the same
// harness: each must end in a clean asperity error (FileError, InvalidParameter) or a
// successful read, never in another exception or a sanitizer report. The seed files must also
// read without error, so a reader that refuses everything fails here.
#include "../fuzz/harness.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "support/file_bytes.hpp"

namespace fs = std::filesystem;
using namespace asperity;

namespace {

const fs::path fuzz_dir = fs::path(__FILE__).parent_path().parent_path() / "fuzz";

std::vector<fs::path> files_in(const fs::path& dir) {
    std::vector<fs::path> files;
    if (fs::is_directory(dir))
        for (const auto& entry : fs::directory_iterator(dir))
            if (entry.is_regular_file())
                files.push_back(entry.path());
    return files;
}

template <class Harness>
std::size_t replay(const std::string& name, Harness&& harness) {
    std::size_t n = 0;
    for (const char* folder : {"regressions", "corpus"})
        for (const fs::path& file : files_in(fuzz_dir / folder / name)) {
            INFO(file.string());
            const std::vector<char> bytes = asperity::testing::read_bytes(file);
            CHECK_NOTHROW(harness(std::span<const char>(bytes)));
            ++n;
        }
    return n;
}

} // namespace

TEST_CASE("the LAMMPS data reader refuses every regression input cleanly") {
    CHECK(replay("lammps_data", fuzz::lammps_data) >= 2);
}
TEST_CASE("the STL reader refuses every regression input cleanly") {
    CHECK(replay("stl", fuzz::stl) >= 2);
}
TEST_CASE("the DEM checkpoint reader refuses every regression input cleanly") {
    CHECK(replay("dem_checkpoint", fuzz::dem_checkpoint) >= 1);
}
TEST_CASE("the MC checkpoint reader refuses every regression input cleanly") {
    CHECK(replay("mc_checkpoint", fuzz::mc_checkpoint) >= 1);
}

TEST_CASE("the seed corpus is valid: every file reads without an error") {
    for (const fs::path& file : files_in(fuzz_dir / "corpus" / "lammps_data")) {
        INFO(file.string());
        CHECK(dem::io::read_lammps_data(file).atoms.size() == 3);
    }
    for (const fs::path& file : files_in(fuzz_dir / "corpus" / "stl")) {
        INFO(file.string());
        CHECK(dem::io::read_stl(file, 1e-3).triangles.size() == 2);
    }
    for (const fs::path& file : files_in(fuzz_dir / "corpus" / "dem_checkpoint")) {
        INFO(file.string());
        auto sim = fuzz::dem_simulation(dem::io::load_checkpoint_particles(file));
        CHECK_NOTHROW(dem::io::restore_checkpoint(file, sim));
        CHECK(sim.particles().owned_count() == 4);
    }
    for (const fs::path& file : files_in(fuzz_dir / "corpus" / "mc_checkpoint")) {
        INFO(file.string());
        auto sampler = fuzz::mc_sampler();
        CHECK_NOTHROW(mc::io::load_checkpoint(sampler, file));
        CHECK(sampler.system().molecule_count() > 0);
    }
}

TEST_CASE("the checkpoint harnesses re-seal a damaged file and leave a sealed one alone") {
    const auto file = files_in(fuzz_dir / "corpus" / "dem_checkpoint").at(0);
    const std::vector<char> good = asperity::testing::read_bytes(file);
    CHECK(fuzz::sealed(good, dem::io::checkpoint_format) == good);
    // One byte of the first section's payload changed: the fresh checksums make it readable.
    std::vector<char> damaged = good;
    damaged[24 + 12] ^= 0x01;
    const std::vector<char> resealed = fuzz::sealed(damaged, dem::io::checkpoint_format);
    if (resealed != damaged) { // three inputs in four are re-sealed
        const fuzz::TemporaryFile tmp(resealed, ".reseal");
        CHECK_NOTHROW((void)dem::io::CheckpointReader(tmp.path()));
    }
}
