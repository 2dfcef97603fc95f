#include "asperity/dem/history/contact_history.hpp"

#include "asperity/dem/neighbour/all_pairs.hpp"
#include "asperity/dem/particles/spatial_order.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

using namespace asperity;
using namespace asperity::dem;

namespace {
struct Spring {
    double s = 0.0; // stands for a law's vector history field: negated when i and j swap
    [[nodiscard]] Spring swapped() const noexcept { return {-s}; }
};

ParticleStore chain(int n) {
    ParticleStore p;
    for (int k = 0; k < n; ++k)
        p.add({.radius = 0.5, .density = 1.0, .position = Vec3(0.99 * k, 0.0, 0.0)});
    return p;
}

double state_of(const ContactHistory<Spring>& h, const HalfPairList& list, const ParticleStore& p,
                ParticleStore::Id a, ParticleStore::Id b, bool& found) {
    double value = 0.0;
    found = false;
    h.for_each_active(list, p, [&](auto id_i, auto id_j, const Spring& s) {
        if (id_i == a && id_j == b) {
            value = s.s;
            found = true;
        }
    });
    return value;
}
} // namespace

TEST_CASE("history follows the id pair through re-sorting and rebuilding") {
    ParticleStore p = chain(6); // pairs (0,1) (1,2) ... (4,5) touch
    AllPairs pairs;
    const PairCutoff cutoff = PairCutoff::contact_only(1, 0.5);
    pairs.build(p, Open{}, cutoff);
    ContactHistory<Spring> h;
    h.attach(pairs.pairs(), p);
    REQUIRE(h.states().size() == 5);
    for (std::size_t i = 0; i < pairs.pairs().rows(); ++i)
        for (std::uint32_t k = pairs.pairs().offsets[i]; k < pairs.pairs().offsets[i + 1]; ++k) {
            // s = 10 id_i + id_j, so every pair's value is distinct.
            h.states()[k].s =
                10.0 * p.id(static_cast<ParticleStore::Index>(i)) + p.id(pairs.pairs().partners[k]);
            h.active()[k] = 1;
        }
    h.active()[0] = 0; // pair (0,1) is not in contact: not kept

    h.detach(pairs.pairs(), p);
    p.reorder(std::vector<ParticleStore::Index>{5, 3, 1, 0, 4, 2});
    p.remove_if([&](ParticleStore::Index i) { return p.id(i) == 4; }); // drops (3,4), (4,5)
    pairs.build(p, Open{}, cutoff);
    CHECK(h.attach(pairs.pairs(), p) == 2);
    CHECK(h.active_count() == 2);
    bool found = false;
    CHECK(state_of(h, pairs.pairs(), p, 1, 2, found) == 12.0);
    CHECK(found);
    CHECK(state_of(h, pairs.pairs(), p, 2, 3, found) == 23.0);
    CHECK(found);
    state_of(h, pairs.pairs(), p, 0, 1, found);
    CHECK_FALSE(found);
    // The re-sort put id 3 before id 2, so pair (2, 3) now sits in the row of id 3 (the list
    // keeps a pair in the row of its smaller index): its slot holds the state seen from id 3.
    const HalfPairList& list = pairs.pairs();
    const ParticleStore::Index row = p.index_of_unchecked(3), partner = p.index_of_unchecked(2);
    REQUIRE(row < partner);
    const auto slot = std::lower_bound(list.partners.begin() + list.offsets[row],
                                       list.partners.begin() + list.offsets[row + 1], partner);
    REQUIRE(*slot == partner);
    CHECK(h.states()[static_cast<std::size_t>(slot - list.partners.begin())].s == -23.0);
}

TEST_CASE("a pair no longer listed loses its history") {
    ParticleStore p = chain(2);
    AllPairs pairs;
    const PairCutoff cutoff = PairCutoff::contact_only(1, 0.5);
    pairs.build(p, Open{}, cutoff);
    ContactHistory<Spring> h;
    h.attach(pairs.pairs(), p);
    h.states()[0].s = 3.0;
    h.active()[0] = 1;
    h.detach(pairs.pairs(), p);
    p.position(1).x() = 5.0;
    pairs.build(p, Open{}, cutoff);
    CHECK(h.attach(pairs.pairs(), p) == 0);
    CHECK(h.states().empty());
}
