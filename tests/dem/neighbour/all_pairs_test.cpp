#include "asperity/dem/neighbour/all_pairs.hpp"

#include "../support/engine_fixtures.hpp"
#include "../support/pair_sets.hpp"

#include <doctest/doctest.h>

using namespace asperity;
using namespace asperity::dem;

static_assert(NeighbourStructure<AllPairs>);

TEST_CASE("AllPairs lists exactly the pairs within the cut-off, once, in the smaller index's row") {
    const Periodic<Axis::x, Axis::y> box(Vec3(0, 0, 0), Vec3(6, 6, 6));
    ParticleStore p = test::random_spheres(200, 0.3, 0.6, box.lo(), box.hi(), box, 0.05, 0.0, 7);
    p.reorder(layer_order(p, 1.0, 2)); // indices no longer follow ids
    const double range = 0.05;
    AllPairs pairs;
    TypePairTable<double> table(1);
    table.set(0, 0, range);
    pairs.build(p, box, PairCutoff(table, 0.6));
    int violations = 0;
    const auto listed = test::listed_pairs(pairs.pairs(), p, violations);
    CHECK(violations == 0);
    CHECK(listed == test::brute_force_pairs(p, box, range, 0.0));
    CHECK(listed.size() > 100); // the packing is dense enough to test something
}

TEST_CASE("pairs of two non-free particles are never listed") {
    ParticleStore p;
    p.add({.radius = 1, .density = 1, .position = Vec3(0, 0, 0), .motion = Motion::fixed});
    p.add({.radius = 1,
           .density = 1,
           .position = Vec3(1, 0, 0),
           .motion = Motion::prescribed,
           .group = 0});
    p.add({.radius = 1, .density = 1, .position = Vec3(0, 1, 0)});
    AllPairs pairs;
    pairs.build(p, Open{}, PairCutoff::contact_only(1, 1.0));
    CHECK(pairs.pairs().size() == 2);
    CHECK(pairs.needs_rebuild(p, Open{}));
}
