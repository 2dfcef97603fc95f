#include "asperity/dem/particles/spatial_order.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>

using namespace asperity;
using namespace asperity::dem;

namespace {
// A 4 x 3 x 2 lattice of unit spacing, stored in reverse x-fastest order.
ParticleStore lattice() {
    ParticleStore p;
    for (int k = 23; k >= 0; --k)
        p.add({.radius = 0.4, .density = 1.0, .position = Vec3(k % 4, (k / 4) % 3, k / 12)});
    return p;
}
} // namespace

TEST_CASE("layer_order is a permutation") {
    const ParticleStore p = lattice();
    const auto order = layer_order(p, 1.0, 2);
    std::vector<ParticleStore::Index> sorted(order.begin(), order.end());
    std::sort(sorted.begin(), sorted.end());
    std::vector<ParticleStore::Index> expected(24);
    std::iota(expected.begin(), expected.end(), 0);
    CHECK(sorted == expected);
}

TEST_CASE("layer_order: layers along the given axis, rows along the longer other axis") {
    // Extents 3 x 2 x 1 cells: for each layer axis, the longer remaining axis steps the rows
    // and the shorter is the fastest.
    struct Case {
        int layer, row, fastest;
    };
    for (const Case c : {Case{2, 0, 1}, Case{0, 1, 2}, Case{1, 0, 2}}) {
        CAPTURE(c.layer);
        ParticleStore p = lattice();
        p.reorder(layer_order(p, 1.0, c.layer));
        const Vec3 size(4, 3, 2);
        for (ParticleStore::Index k = 0; k < 24; ++k) {
            const auto fast = static_cast<ParticleStore::Index>(size[c.fastest]);
            const auto row = static_cast<ParticleStore::Index>(size[c.row]);
            CHECK(p.position(k)[c.fastest] == double(k % fast));
            CHECK(p.position(k)[c.row] == double(k / fast % row));
            CHECK(p.position(k)[c.layer] == double(k / (fast * row)));
        }
    }
}

TEST_CASE("layer_order keeps the current order within a cell and refuses bad arguments") {
    ParticleStore p = lattice();
    // Cells of 10: every particle in one cell, so the order is unchanged.
    const auto order = layer_order(p, 10.0, 2);
    for (ParticleStore::Index k = 0; k < 24; ++k)
        CHECK(order[k] == k);
    CHECK_THROWS_AS((void)layer_order(p, 0.0, 2), InvalidParameter);
    CHECK_THROWS_AS((void)layer_order(p, 1.0, 3), InvalidParameter);
    // 3 m across in cells of 1e-7 m: more than 2^21 cells along x.
    CHECK_THROWS_AS((void)layer_order(p, 1e-7, 2), InvalidParameter);
    CHECK_NOTHROW((void)layer_order(p, 3.0 / (1 << 20), 2));
}

TEST_CASE("layer_order with bands: one band after the other, each layer by layer") {
    // Layers along z, rows along x (the longer other axis: 3 cells against 2), which two
    // bands cut at 1.5 cells: x in {0, 1}, then x in {2, 3}.
    ParticleStore p = lattice();
    p.reorder(layer_order(p, 1.0, 2, 2));
    for (ParticleStore::Index k = 0; k < 24; ++k) {
        const Vec3 x = p.position(k);
        const ParticleStore::Index band = k / 12, within = k % 12;
        CHECK(x.x() == double(2 * band + within / 3 % 2));
        CHECK(x.y() == double(within % 3));
        CHECK(x.z() == double(within / 6));
    }
    CHECK(layer_order(p, 1.0, 2, 1) == layer_order(p, 1.0, 2));
    CHECK_THROWS_WITH_AS((void)layer_order(p, 1.0, 2, 0), doctest::Contains("'strips'"),
                         InvalidParameter);
}

TEST_CASE("layer_strips: bands of at most about layer_particles per layer") {
    // The 275 400 bed: 98 layers of one diameter along x, 2 810 particles each.
    CHECK(layer_strips(275400, 98.0, 1.0, 2048) == 2);
    CHECK(layer_strips(275400, 98.0, 1.0, 1406) == 2);
    CHECK(layer_strips(275400, 98.0, 1.0, 1405) == 3);
    CHECK(layer_strips(30600, 24.0, 1.0, 2048) == 1);
    CHECK(layer_strips(100, 0.0, 1.0, 10) == 10); // flat: one layer
    CHECK_THROWS_AS((void)layer_strips(100, 1.0, 1.0, 0), InvalidParameter);
    CHECK_THROWS_AS((void)layer_strips(100, 1.0, 0.0, 10), InvalidParameter);
}
