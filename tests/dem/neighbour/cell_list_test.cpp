#include "asperity/dem/neighbour/all_pairs.hpp"
#include "asperity/dem/neighbour/cell_list.hpp"

#include "../support/engine_fixtures.hpp"
#include "../support/pair_sets.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace asperity;
using namespace asperity::dem;

static_assert(NeighbourStructure<CellList>);

namespace {
template <class B>
void check_against_brute_force(ParticleStore& p, const B& box, double range) {
    CellList cells;
    TypePairTable<double> table(1);
    table.set(0, 0, range);
    double r_max = 0.0;
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
        r_max = std::max(r_max, p.radius(i));
    cells.build(p, box, PairCutoff(table, r_max));
    int violations = 0;
    const auto listed = test::listed_pairs(cells.pairs(), p, violations);
    CHECK(violations == 0);
    CHECK(listed == test::brute_force_pairs(p, box, range, 0.0));
}
} // namespace

TEST_CASE("CellList agrees with brute force for a 10x polydisperse periodic packing") {
    const Periodic<Axis::x, Axis::y> box(Vec3(0, 0, 0), Vec3(12, 12, 12));
    // Radii 0.1 .. 1.0: the median sets the cells, the large spheres reach several cells.
    ParticleStore p = test::random_spheres(600, 0.1, 1.0, box.lo(), box.hi(), box, 0.1, 0.0, 11);
    check_against_brute_force(p, box, 0.02);
}

TEST_CASE("CellList finds pairs through every face, edge and corner of a periodic box") {
    const Periodic<Axis::x, Axis::y, Axis::z> box(Vec3(-1, -1, -1), Vec3(1, 1, 1));
    ParticleStore p;
    // One sphere in each of the 8 corners: each is within reach of the 7 others through the
    // faces, edges and the corner (gaps 0.1 per axis, cut-off 0.2 > 0.1 sqrt(3)).
    for (int c = 0; c < 8; ++c)
        p.add({.radius = 0.1,
               .density = 1.0,
               .position = Vec3(c & 1 ? 0.95 : -0.95, c & 2 ? 0.95 : -0.95, c & 4 ? 0.95 : -0.95)});
    check_against_brute_force(p, box, 0.0);
    CellList cells;
    cells.build(p, box, PairCutoff::contact_only(1, 0.1));
    CHECK(cells.pairs().size() == 28); // 8 choose 2: the corner spheres are mutual images
}

TEST_CASE("CellList with fewer than three cells along a periodic axis counts each pair once") {
    const Periodic<Axis::x> box(Vec3(0, 0, 0), Vec3(2.5, 10, 10));
    ParticleStore p = test::random_spheres(40, 0.5, 0.6, box.lo(), box.hi(), box, 0.2, 0.0, 3);
    check_against_brute_force(p, box, 0.0);
}

namespace {
// The oracle list (AllPairs tests every pair with the same acceptance rule): a CellList must
// reproduce it exactly, rows and sorted partners, not just the set of pairs.
template <class B>
void check_identical_to_all_pairs(const ParticleStore& p, const B& box, const PairCutoff& cutoff) {
    AllPairs oracle;
    oracle.build(p, box, cutoff);
    CellList cells;
    cells.build(p, box, cutoff);
    CHECK(cells.pairs().offsets == oracle.pairs().offsets);
    CHECK(cells.pairs().partners == oracle.pairs().partners);
    CHECK(oracle.pairs().size() > 50); // dense enough to test something
}

// Two types with different ranges, 1/7 of the particles fixed, radii 0.1 .. 1.0.
ParticleStore mixed_packing(const Vec3& lo, const Vec3& hi, std::size_t n, std::uint64_t seed) {
    const Open open;
    const ParticleStore base = test::random_spheres(n, 0.1, 1.0, lo, hi, open, 0.1, 0.0, seed);
    ParticleStore p;
    for (ParticleStore::Index i = 0; i < base.owned_count(); ++i)
        p.add({.radius = base.radius(i),
               .density = 1.0,
               .type = i % 2,
               .position = base.position(i),
               .motion = i % 7 == 0 ? Motion::fixed : Motion::free});
    p.reorder(layer_order(p, 1.0, 2));
    return p;
}

PairCutoff mixed_cutoff() {
    TypePairTable<double> range(2);
    range.set(0, 0, 0.02);
    range.set(0, 1, 0.05);
    range.set(1, 1, 0.0);
    return {range, 1.0};
}
} // namespace

TEST_CASE("CellList reproduces the all-pairs list exactly: polydisperse, two types, fixed") {
    // Periodic with many cells (images known from the cells), an open box, and periodic axes
    // of 3 and 4 cells (images from minimum_image), and 2 cells (no half stencil).
    const ParticleStore p = mixed_packing(Vec3(0, 0, 0), Vec3(14, 14, 14), 700, 21);
    check_identical_to_all_pairs(
        p, Periodic<Axis::x, Axis::y, Axis::z>(Vec3(0, 0, 0), Vec3(14, 14, 14)), mixed_cutoff());
    check_identical_to_all_pairs(p, Open{}, mixed_cutoff());
    // A monodisperse, all-free packing takes the fastest search path.
    const Periodic<Axis::x, Axis::y> box(Vec3(0, 0, 0), Vec3(10, 10, 10));
    const ParticleStore mono =
        test::random_spheres(500, 0.5, 0.5, box.lo(), box.hi(), box, 0.05, 0.0, 4);
    check_identical_to_all_pairs(mono, box, PairCutoff::contact_only(1, 0.5));
    for (const double side : {3.3, 4.4, 2.2}) { // 3, 4 and 2 cells of edge ~1.05 per axis
        const Periodic<Axis::x, Axis::y, Axis::z> small_box(Vec3(0, 0, 0), Vec3::Constant(side));
        const ParticleStore q =
            test::random_spheres(static_cast<std::size_t>(side * side * side / 4.0), 0.5, 0.5,
                                 small_box.lo(), small_box.hi(), small_box, 0.05, 0.0, 8);
        AllPairs oracle;
        oracle.build(q, small_box, PairCutoff::contact_only(1, 0.5));
        CellList cells;
        cells.build(q, small_box, PairCutoff::contact_only(1, 0.5));
        CHECK(cells.pairs().partners == oracle.pairs().partners);
        CHECK(cells.pairs().offsets == oracle.pairs().offsets);
    }
}

TEST_CASE("CellList: particles outside the periodic box are binned at its faces and still found") {
    const Periodic<Axis::x, Axis::y> box(Vec3(0, 0, 0), Vec3(10, 10, 10));
    ParticleStore p = test::random_spheres(400, 0.5, 0.5, box.lo(), box.hi(), box, 0.05, 0.0, 13);
    // Unwrapped by a few tenths of a diameter, as between two wraps of a simulation.
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
        if (p.position(i).x() < 0.6)
            p.position(i).x() -= 0.3;
    check_identical_to_all_pairs(p, box, PairCutoff::contact_only(1, 0.5));
}

TEST_CASE("CellList: the list does not depend on the thread count or on earlier builds") {
    const Periodic<Axis::x, Axis::y, Axis::z> box(Vec3(0, 0, 0), Vec3(24, 24, 21));
    // 6000 spheres on a jittered lattice: above the size at which the search is threaded.
    ParticleStore p;
    std::mt19937_64 rng(5);
    for (int i = 0; i < 20; ++i)
        for (int j = 0; j < 20; ++j)
            for (int k = 0; k < 15; ++k) {
                const double radius = 0.3 + 0.4 * test::uniform01(rng);
                Vec3 x(1.2 * i, 1.2 * j, 1.4 * k);
                for (int a = 0; a < 3; ++a)
                    x[a] += 0.2 * test::uniform01(rng);
                p.add({.radius = radius, .density = 1.0, .position = x});
            }
    const PairCutoff cutoff = PairCutoff::contact_only(1, 0.7);
    CellList serial;
    serial.build(p, box, cutoff);
    CHECK(serial.pairs().size() > 1000);
    CellList threaded;
    for (const std::size_t threads : {2, 3, 4}) {
        threaded.build(p, box, cutoff, threads);
        CHECK(threaded.pairs().offsets == serial.pairs().offsets);
        CHECK(threaded.pairs().partners == serial.pairs().partners);
    }
    // Reused buffers after removing and adding particles: the same list as a fresh structure.
    p.remove_if([](ParticleStore::Index i) { return i % 5 == 0; });
    p.add({.radius = 0.5, .density = 1.0, .position = Vec3(0.7, 0.7, 0.1)});
    threaded.build(p, box, cutoff, 2);
    serial.build(p, box, cutoff);
    CellList fresh;
    fresh.build(p, box, cutoff);
    CHECK(threaded.pairs().partners == fresh.pairs().partners);
    CHECK(serial.pairs().offsets == fresh.pairs().offsets);
    CHECK(serial.pairs().partners == fresh.pairs().partners);
    CHECK(fresh.pairs().rows() == p.owned_count());
}
