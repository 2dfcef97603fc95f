#pragma once
// Reads an STL triangle mesh, ASCII (`solid ... facet normal ... outer loop vertex x y z ...`)
// or binary (80-byte header, uint32 count, 50 bytes per triangle, little-endian float32), told
// apart by the file size (binary files may also begin with "solid"); a file of another size
// that holds bytes no text holds is a binary file cut short (or padded), and is reported as
// that. Coordinates are multiplied by `scale` to give metres (STL has no units: 1e-3 for a CAD
// file in mm); a coordinate that is not finite, in the file or after scaling, is refused.
// Identical vertices are merged, so ASCII and binary versions of one mesh give the same
// TriangleMesh. Facet normals in the file are ignored; the winding defines the normal. Errors
// (a directory or missing file included) throw FileError naming the file.
#include "asperity/core/error.hpp"
#include "asperity/dem/io/detail/input_file.hpp"
#include "asperity/dem/wall/triangle_mesh.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace asperity::dem::io {

namespace detail {

class MeshBuilder {
public:
    explicit MeshBuilder(double scale) : scale_(scale) {}
    /// Adds the triangle scaled to metres; false (nothing added) when a scaled coordinate is
    /// not finite.
    [[nodiscard]] bool add_triangle(const std::array<Vec3, 3>& corners) {
        for (const Vec3& c : corners)
            if (!(c * scale_).allFinite())
                return false;
        std::array<std::uint32_t, 3> t{};
        for (int k = 0; k < 3; ++k) {
            const Vec3 v = corners[k] * scale_;
            const auto key = std::make_tuple(v.x(), v.y(), v.z());
            const auto [it, added] =
                index_.emplace(key, static_cast<std::uint32_t>(mesh_.vertices.size()));
            if (added)
                mesh_.vertices.push_back(v);
            t[k] = it->second;
        }
        if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) // drop degenerate slivers
            mesh_.triangles.push_back(t);
        return true;
    }
    TriangleMesh take() { return std::move(mesh_); }

private:
    double scale_;
    TriangleMesh mesh_;
    std::map<std::tuple<double, double, double>, std::uint32_t> index_;
};

inline float little_endian_float(const char* bytes) {
    std::uint32_t bits;
    std::memcpy(&bits, bytes, 4);
    if constexpr (std::endian::native == std::endian::big)
        bits = __builtin_bswap32(bits);
    return std::bit_cast<float>(bits);
}

/// Whether `bytes` could be ASCII STL: printable ASCII and white space only (a binary file's
/// float32 coordinates and count put other bytes in almost every facet).
inline bool looks_like_text(const std::string& bytes) {
    for (const char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        if (!((u >= 0x20 && u < 0x7f) || (u >= 0x09 && u <= 0x0d)))
            return false;
    }
    return true;
}

} // namespace detail

[[nodiscard]] inline TriangleMesh read_stl(const std::filesystem::path& path, double scale = 1.0) {
    check::positive("scale", scale, "m per STL unit");
    (void)detail::input_file_size(path, "STL file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw FileError("asperity: cannot open STL file '" + path.string() + "'");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto fail = [&](const std::string& why) -> FileError {
        return FileError("asperity: STL file '" + path.string() + "': " + why);
    };
    const auto unscalable = [&](std::size_t triangle) {
        return fail("triangle " + std::to_string(triangle) +
                    " has a coordinate that is not finite "
                    "after scaling by " +
                    detail::number_text(scale));
    };
    detail::MeshBuilder builder(scale);
    bool binary = false;
    std::uint32_t count = 0;
    if (bytes.size() >= 84) {
        std::memcpy(&count, bytes.data() + 80, 4);
        if constexpr (std::endian::native == std::endian::big)
            count = __builtin_bswap32(count);
        binary = bytes.size() == 84 + 50 * static_cast<std::size_t>(count);
    }
    if (!binary && !detail::looks_like_text(bytes)) {
        if (bytes.size() < 84)
            throw fail("truncated binary STL: " + std::to_string(bytes.size()) +
                       " bytes, shorter than the 84-byte header and count");
        const std::uint64_t expected = 84 + 50 * static_cast<std::uint64_t>(count);
        throw fail(std::string(bytes.size() < expected ? "truncated" : "oversized") +
                   " binary STL: the header declares " + std::to_string(count) +
                   " triangles (84 + 50 x " + std::to_string(count) + " = " +
                   std::to_string(expected) + " bytes), the file has " +
                   std::to_string(bytes.size()) + " bytes");
    }
    if (binary) {
        for (std::size_t t = 0; t < count; ++t) {
            const char* facet = bytes.data() + 84 + 50 * t + 12; // skip the normal
            std::array<Vec3, 3> c;
            for (int k = 0; k < 3; ++k)
                for (int a = 0; a < 3; ++a) {
                    c[k][a] = detail::little_endian_float(facet + 12 * k + 4 * a);
                    if (!std::isfinite(c[k][a]))
                        throw fail("non-finite coordinate in triangle " + std::to_string(t));
                }
            if (!builder.add_triangle(c))
                throw unscalable(t);
        }
    } else {
        if (bytes.compare(0, 5, "solid") != 0)
            throw fail("neither ASCII (no leading 'solid') nor binary (size " +
                       std::to_string(bytes.size()) + " is not 84 + 50 n)");
        std::istringstream text(bytes);
        std::string word;
        std::array<Vec3, 3> c;
        int corner = 0;
        std::size_t facets = 0;
        bool closed = false;
        while (text >> word) {
            if (word == "vertex") {
                if (corner == 3)
                    throw fail("a facet with more than three vertices");
                if (!(text >> c[corner].x() >> c[corner].y() >> c[corner].z()))
                    throw fail("unreadable vertex coordinates");
                ++corner;
            } else if (word == "endfacet") {
                if (corner != 3)
                    throw fail("a facet with " + std::to_string(corner) + " vertices");
                if (!builder.add_triangle(c))
                    throw unscalable(facets);
                ++facets;
                corner = 0;
            } else if (word == "endsolid") {
                closed = true;
                break;
            }
        }
        if (!closed)
            throw fail("truncated ASCII STL (no 'endsolid')");
    }
    TriangleMesh mesh = builder.take();
    if (mesh.triangles.empty())
        throw fail("no triangles");
    return mesh;
}

} // namespace asperity::dem::io
