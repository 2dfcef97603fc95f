#pragma once
// Independent reference for the neighbour tests: every pair closer than R_i + R_j + range +
// skin, found by brute force with its own nearest-image search (all 27 images), as id pairs.
#include "asperity/dem/engine.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace asperity::test {

using IdPairs = std::set<std::pair<dem::ParticleStore::Id, dem::ParticleStore::Id>>;

template <class B>
IdPairs brute_force_pairs(const dem::ParticleStore& p, const B& box, double range, double skin) {
    IdPairs out;
    const Vec3 length = box.hi() - box.lo();
    for (dem::ParticleStore::Index i = 0; i < p.owned_count(); ++i)
        for (dem::ParticleStore::Index j = i + 1; j < p.owned_count(); ++j) {
            if (!p.is_free(i) && !p.is_free(j))
                continue;
            double best = 1e300;
            for (int a = -1; a <= 1; ++a)
                for (int b = -1; b <= 1; ++b)
                    for (int c = -1; c <= 1; ++c) {
                        const Vec3 shift(box.is_periodic(0) ? a * length.x() : 0.0,
                                         box.is_periodic(1) ? b * length.y() : 0.0,
                                         box.is_periodic(2) ? c * length.z() : 0.0);
                        best = std::min(best, (p.position(i) - p.position(j) + shift).norm());
                    }
            if (best < p.radius(i) + p.radius(j) + range + skin)
                out.insert(std::minmax(p.id(i), p.id(j)));
        }
    return out;
}

/// The list's pairs as id pairs (smaller id first); also checks the list's invariants (row =
/// smaller index, ascending partners, no duplicates) and counts violations.
inline IdPairs listed_pairs(const dem::HalfPairList& list, const dem::ParticleStore& p,
                            int& violations) {
    IdPairs out;
    for (std::size_t i = 0; i < list.rows(); ++i) {
        const auto row = list.row(i);
        for (std::size_t k = 0; k < row.size(); ++k) {
            if (row[k] <= i || (k > 0 && row[k - 1] >= row[k]))
                ++violations;
            if (!out.insert(
                        std::minmax(p.id(static_cast<dem::ParticleStore::Index>(i)), p.id(row[k])))
                     .second)
                ++violations;
        }
    }
    return out;
}

} // namespace asperity::test
