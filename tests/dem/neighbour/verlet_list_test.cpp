#include "asperity/dem/neighbour/verlet_list.hpp"

#include "../support/engine_fixtures.hpp"
#include "../support/pair_sets.hpp"

#include <doctest/doctest.h>

using namespace asperity;
using namespace asperity::dem;

static_assert(NeighbourStructure<VerletList>);

TEST_CASE("VerletList lists every pair within cut-off + skin, polydisperse and periodic") {
    const Periodic<Axis::x, Axis::z> box(Vec3(0, 0, 0), Vec3(15, 15, 15));
    ParticleStore p = test::random_spheres(500, 0.15, 1.5, box.lo(), box.hi(), box, 0.1, 0.0, 5);
    const double skin = 0.1;
    VerletList list(skin);
    list.build(p, box, PairCutoff::contact_only(1, 1.5));
    int violations = 0;
    const auto listed = test::listed_pairs(list.pairs(), p, violations);
    CHECK(violations == 0);
    CHECK(listed == test::brute_force_pairs(p, box, 0.0, skin));
}

TEST_CASE("VerletList rebuilds once a particle has moved more than half the skin") {
    const Periodic<Axis::x> box(Vec3(0, 0, 0), Vec3(10, 10, 10));
    ParticleStore p = test::random_spheres(50, 0.4, 0.5, box.lo(), box.hi(), box, 0.0, 0.0, 9);
    VerletList list(0.2);
    CHECK(list.needs_rebuild(p, box)); // never built
    list.build(p, box, PairCutoff::contact_only(1, 0.5));
    CHECK_FALSE(list.needs_rebuild(p, box));
    p.position(7).y() += 0.099;
    CHECK_FALSE(list.needs_rebuild(p, box));
    p.position(7).y() += 0.002;
    CHECK(list.needs_rebuild(p, box));
    list.build(p, box, PairCutoff::contact_only(1, 0.5));
    // Wrapping across the periodic face is no displacement.
    p.position(3).x() += 10.0;
    CHECK_FALSE(list.needs_rebuild(p, box));
    p.reorder(layer_order(p, 1.0, 2));
    CHECK(list.needs_rebuild(p, box)); // the layout changed
    VerletList no_skin;
    CHECK_THROWS_AS(no_skin.build(p, box, PairCutoff::contact_only(1, 0.5)), InvalidParameter);
}

TEST_CASE("VerletList: the displacement check gives the same answer for any split into parts") {
    // 10 648 spheres on a lattice of spacing 1; parts of 1 to 4 threads, equal and unequal.
    const Periodic<Axis::x, Axis::y, Axis::z> box(Vec3(0, 0, 0), Vec3(22, 22, 22));
    ParticleStore p;
    for (int i = 0; i < 22; ++i)
        for (int j = 0; j < 22; ++j)
            for (int k = 0; k < 22; ++k)
                p.add(
                    {.radius = 0.45, .density = 1.0, .position = Vec3(i + 0.5, j + 0.5, k + 0.5)});
    const double skin = 0.2;
    VerletList list(skin);
    list.build(p, box, PairCutoff::contact_only(1, 0.45), 2);
    const auto n = static_cast<ParticleStore::Index>(p.owned_count());
    const std::vector<std::vector<std::size_t>> splits{
        {}, {0, n}, {0, n / 2, n}, {0, 10, n / 2 + 2, n}, {0, n / 4, n / 2, 3 * n / 4, n}};
    for (const auto& split : splits) {
        CAPTURE(split.size());
        const parallel::Parts parts(split);
        CHECK_FALSE(list.needs_rebuild(p, box, parts));
        // Just below and just above skin / 2, for the first, a middle and the last particle
        // (in different parts).
        for (const ParticleStore::Index i : {ParticleStore::Index{0}, n / 2 + 1, n - 1}) {
            CAPTURE(i);
            const Vec3 x0 = p.position(i);
            p.position(i) += Vec3(0.0, 0.0999, 0.0);
            CHECK_FALSE(list.needs_rebuild(p, box, parts));
            p.position(i) = x0 + Vec3(0.06, 0.06, 0.06); // |d| = 0.104 > skin / 2
            CHECK(list.needs_rebuild(p, box, parts));
            p.position(i) = x0 + Vec3(22.0, 0.0, -22.0); // a periodic image: no displacement
            CHECK_FALSE(list.needs_rebuild(p, box, parts));
            p.position(i) = x0;
        }
    }
}

TEST_CASE("VerletList: repeated and threaded builds give the identical list") {
    const Periodic<Axis::x, Axis::y> box(Vec3(0, 0, 0), Vec3(15, 15, 15));
    ParticleStore p = test::random_spheres(500, 0.15, 1.5, box.lo(), box.hi(), box, 0.1, 0.0, 6);
    p.reorder(layer_order(p, 1.0, 2));
    VerletList first(0.1), again(0.1);
    first.build(p, box, PairCutoff::contact_only(1, 1.5));
    for (const std::size_t threads : {1, 2, 1}) {
        again.build(p, box, PairCutoff::contact_only(1, 1.5), threads);
        CHECK(again.pairs().offsets == first.pairs().offsets);
        CHECK(again.pairs().partners == first.pairs().partners);
    }
    CHECK(again.build_count() == 3);
}
