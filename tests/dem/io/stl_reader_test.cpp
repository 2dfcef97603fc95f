// STL: the ASCII and the binary encoding of one mesh read to the same TriangleMesh; truncated
// or malformed files are refused.
#include "asperity/dem/io/stl_reader.hpp"

#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace asperity;
using namespace asperity::dem;

namespace {
// A unit square in z = 0 as two triangles, plus a tetrahedron-like third facet sharing an
// edge. Coordinates are exactly representable in float32, so both encodings hold one value.
const float corners[3][3][3] = {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}},
                                {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                                {{0, 0, 0}, {0.5f, 0.25f, 2}, {1, 0, 0}}};

std::filesystem::path write_ascii(const std::string& name, bool truncate = false) {
    const auto path = std::filesystem::temp_directory_path() / name;
    std::ofstream out(path);
    out << "solid square\n";
    for (const auto& facet : corners) {
        out << "  facet normal 0 0 1\n    outer loop\n";
        for (const auto& v : facet)
            out << "      vertex " << v[0] << ' ' << v[1] << ' ' << v[2] << '\n';
        out << "    endloop\n  endfacet\n";
    }
    if (!truncate)
        out << "endsolid square\n";
    return path;
}

std::filesystem::path write_binary(const std::string& name, std::size_t cut = 0) {
    const auto path = std::filesystem::temp_directory_path() / name;
    std::string bytes(80, ' ');
    bytes.replace(0, 5, "solid"); // binary STL headers often start with "solid" too
    const std::uint32_t count = 3;
    bytes.append(reinterpret_cast<const char*>(&count), 4);
    for (const auto& facet : corners) {
        const float normal[3] = {0, 0, 1};
        bytes.append(reinterpret_cast<const char*>(normal), 12);
        bytes.append(reinterpret_cast<const char*>(facet), 36);
        bytes.append(2, '\0');
    }
    bytes.resize(bytes.size() - cut);
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}
} // namespace

TEST_CASE("ASCII and binary STL give the same mesh, with shared vertices merged") {
    const TriangleMesh a = io::read_stl(write_ascii("asperity_a.stl"), 1e-3);
    const TriangleMesh b = io::read_stl(write_binary("asperity_b.stl"), 1e-3);
    REQUIRE(a.triangles.size() == 3);
    CHECK(a.vertices.size() == 5);
    CHECK(a.vertices == b.vertices);
    CHECK(a.triangles == b.triangles);
    CHECK(a.vertices[1] == Vec3(1e-3, 0, 0)); // scaled to metres
    CHECK(a.normal(0).isApprox(Vec3::UnitZ()));
}

TEST_CASE("truncated and malformed STL files are refused") {
    CHECK_THROWS_AS((void)io::read_stl(write_ascii("asperity_t.stl", true)), FileError);
    // A binary file cut short no longer matches 84 + 50 n and is not valid ASCII either.
    CHECK_THROWS_AS((void)io::read_stl(write_binary("asperity_tb.stl", 10)), FileError);
    const auto junk = std::filesystem::temp_directory_path() / "asperity_junk.stl";
    std::ofstream(junk) << "not an stl file at all";
    CHECK_THROWS_AS((void)io::read_stl(junk), FileError);
    CHECK_THROWS_AS((void)io::read_stl(junk, -1.0), InvalidParameter);
}

namespace {
std::string error_of(const std::filesystem::path& path, double scale = 1.0) {
    try {
        (void)io::read_stl(path, scale);
    } catch (const FileError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST_CASE("a binary file cut short is reported as binary, even with a 'solid' header") {
    // 84 + 3 x 50 = 234 bytes declared; 224 and 100 remain.
    const std::string cut = error_of(write_binary("asperity_cut.stl", 10));
    CHECK(cut.find("truncated binary STL: the header declares 3 triangles (84 + 50 x 3 = 234 "
                   "bytes), the file has 224 bytes") != std::string::npos);
    CHECK(error_of(write_binary("asperity_cut2.stl", 134)).find("the file has 100 bytes") !=
          std::string::npos);
    // Header and count only: the count's bytes are not text.
    CHECK(error_of(write_binary("asperity_cut3.stl", 150)).find("the file has 84 bytes") !=
          std::string::npos);
    // Cut inside the header, the file is "solid" and spaces: text, read (and refused) as ASCII.
    CHECK(error_of(write_binary("asperity_cut5.stl", 184)).find("truncated ASCII STL") !=
          std::string::npos);
    const auto zeros = std::filesystem::temp_directory_path() / "asperity_zeros.stl";
    std::ofstream(zeros, std::ios::binary) << std::string(60, '\0');
    CHECK(error_of(zeros).find("truncated binary STL: 60 bytes, shorter than the 84-byte") !=
          std::string::npos);
    // A truncated ASCII file is still reported as ASCII.
    CHECK(error_of(write_ascii("asperity_cut4.stl", true)).find("truncated ASCII STL") !=
          std::string::npos);
}

TEST_CASE("coordinates that overflow when scaled, and directories, are refused") {
    // Coordinates up to 1 in triangles 0 and 1, z = 2 in triangle 2: a scale of 1e308 leaves
    // the first two finite and makes the third infinite, which is named.
    CHECK(error_of(write_binary("asperity_big.stl"), 1e308)
              .find("triangle 2 has a coordinate that is not finite after scaling by 1e+308") !=
          std::string::npos);
    CHECK(error_of(write_ascii("asperity_big.stl"), 1e308).find("triangle 2 has a coordinate") !=
          std::string::npos);
    CHECK(io::read_stl(write_ascii("asperity_fine.stl"), 1e300).vertices.size() == 5);
    const std::string directory = error_of(std::filesystem::temp_directory_path());
    CHECK(directory.find("cannot open STL file") != std::string::npos);
    CHECK(directory.find("is a directory") != std::string::npos);
    CHECK(error_of(std::filesystem::temp_directory_path() / "asperity_no_such.stl")
              .find("no such file") != std::string::npos);
}
