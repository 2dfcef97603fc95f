#include "asperity/dem/particles/spatial_order.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>

using namespace asperity;
using namespace asperity::dem;

TEST_CASE("Morton keys interleave the cell coordinates") {
    CHECK(morton_key(1, 0, 0) == 1);
    CHECK(morton_key(0, 1, 0) == 2);
    CHECK(morton_key(0, 0, 1) == 4);
    CHECK(morton_key(3, 0, 0) == 9);
    CHECK(morton_key(0x1fffff, 0x1fffff, 0x1fffff) == (std::uint64_t{1} << 63) - 1);
}

TEST_CASE("morton_order is a permutation that brings neighbouring cells together") {
    ParticleStore p;
    // A 4 x 4 x 4 lattice stored in reverse x-fastest order.
    for (int k = 63; k >= 0; --k)
        p.add({.radius = 0.4, .density = 1.0, .position = Vec3(k % 4, (k / 4) % 4, k / 16)});
    const auto order = morton_order(p, 1.0);
    std::vector<ParticleStore::Index> sorted(order.begin(), order.end());
    std::sort(sorted.begin(), sorted.end());
    std::vector<ParticleStore::Index> expected(64);
    std::iota(expected.begin(), expected.end(), 0);
    CHECK(sorted == expected);
    p.reorder(order);
    // The first 8 along the curve fill the 2 x 2 x 2 corner block.
    for (ParticleStore::Index k = 0; k < 8; ++k)
        CHECK(p.position(k).maxCoeff() <= 1.0);
    CHECK_THROWS_AS((void)morton_order(p, 0.0), InvalidParameter);
}

TEST_CASE("morton_order with slabs: slab-major, equal counts, Morton order within each slab") {
    ParticleStore p;
    for (int k = 63; k >= 0; --k) // a 4 x 4 x 4 lattice, reverse x-fastest order
        p.add({.radius = 0.4, .density = 1.0, .position = Vec3(k % 4, (k / 4) % 4, k / 16)});
    for (const int axis : {0, 1, 2}) {
        CAPTURE(axis);
        ParticleStore q = p;
        q.reorder(morton_order(q, 1.0, Slabs{2, axis}));
        // Slab 0 is the half with coordinate 0 or 1 along the axis, slab 1 the other half.
        for (ParticleStore::Index k = 0; k < 64; ++k)
            CHECK((q.position(k)[axis] <= 1.0) == (k < 32));
        // Within slab 0 the curve still starts with the 2 x 2 x 2 corner block.
        for (ParticleStore::Index k = 0; k < 8; ++k)
            CHECK(q.position(k).maxCoeff() <= 1.0);
    }
    // Four slabs along z: one lattice layer each.
    ParticleStore q = p;
    q.reorder(morton_order(q, 1.0, Slabs{4, 2}));
    for (ParticleStore::Index k = 0; k < 64; ++k)
        CHECK(q.position(k).z() == double(k / 16));
    // One slab is the plain Morton order.
    CHECK(morton_order(p, 1.0, Slabs{1, 0}) == morton_order(p, 1.0));
    CHECK_THROWS_AS((void)morton_order(p, 1.0, Slabs{2, 3}), InvalidParameter);
}
