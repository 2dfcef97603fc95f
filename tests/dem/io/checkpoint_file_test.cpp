// The checkpoint container: sections round-trip exactly; every kind of damage is refused with a
// FileError that names it (truncation, a flipped bit anywhere, wrong magic, newer version).
#include "asperity/dem/io/checkpoint_file.hpp"

#include "../../support/file_bytes.hpp"

#include <doctest/doctest.h>

#include <filesystem>

using namespace asperity;
using namespace asperity::dem::io;

namespace {
std::filesystem::path sample(const std::string& name) {
    const auto path = std::filesystem::temp_directory_path() / name;
    CheckpointWriter w;
    const std::vector<double> x = {1.0, -2.5, 1e-300, 0.1};
    w.put(section_tag("POSN"), std::span<const double>(x));
    w.put_value(section_tag("STEP"), std::uint64_t{123456789});
    w.write(path);
    return path;
}
using testing::read_bytes;
using testing::write_bytes;
std::string refusal(const std::filesystem::path& p) {
    try {
        CheckpointReader r(p);
    } catch (const FileError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST_CASE("FNV-1a 64 matches its published test vectors") {
    // From the FNV reference test suite: "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c.
    CHECK(fnv1a64({}) == 0xcbf29ce484222325ULL);
    const char a = 'a';
    CHECK(fnv1a64(std::span<const char>(&a, 1)) == 0xaf63dc4c8601ec8cULL);
    const std::string foobar = "foobar";
    CHECK(fnv1a64(std::span<const char>(foobar.data(), foobar.size())) == 0x85944171f73967e8ULL);
}

TEST_CASE("sections read back exactly") {
    const CheckpointReader r(sample("asperity_ck_ok.bin"));
    CHECK(r.get<double>(section_tag("POSN")) == std::vector<double>{1.0, -2.5, 1e-300, 0.1});
    CHECK(r.get_value<std::uint64_t>(section_tag("STEP")) == 123456789);
    CHECK(!r.has(section_tag("NONE")));
    CHECK_THROWS_AS((void)r.get<double>(section_tag("NONE")), FileError);
    CHECK_THROWS_AS((void)r.get<double>(section_tag("POSN"), 3), FileError);
}

TEST_CASE("truncated, corrupted, foreign and newer checkpoints are refused") {
    const auto path = sample("asperity_ck_bad.bin");
    const std::vector<char> good = read_bytes(path);
    for (std::size_t cut : {std::size_t{1}, std::size_t{9}, good.size() - 10}) {
        write_bytes(path, std::vector<char>(good.begin(), good.end() - static_cast<long>(cut)));
        CHECK(refusal(path).find("truncated") != std::string::npos);
    }
    for (std::size_t at = 24; at < good.size(); at += 7) { // payload and checksum bytes
        std::vector<char> bad = good;
        bad[at] ^= 0x10;
        write_bytes(path, bad);
        CHECK(refusal(path).find("checksum mismatch") != std::string::npos);
    }
    std::vector<char> bad = good;
    bad[0] = 'X';
    write_bytes(path, bad);
    CHECK(refusal(path).find("bad magic") != std::string::npos);
    bad = good;
    bad[8] = 9; // version 9
    write_bytes(path, bad);
    CHECK(refusal(path).find("format version 9") != std::string::npos);
    CHECK(refusal(path.string() + ".missing").find("cannot open") != std::string::npos);
}
