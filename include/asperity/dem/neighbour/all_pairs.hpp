#pragma once
// The reference neighbour structure: tests every pair, O(N^2), rebuilt every step. It is the
// oracle the other structures are tested against, and fine for a few hundred particles.
#include "asperity/dem/neighbour/concepts.hpp"
#include "asperity/dem/neighbour/detail/half_list_builder.hpp"

namespace asperity::dem {

class AllPairs {
public:
    [[nodiscard]] static constexpr double skin() noexcept { return 0.0; }
    template <class Boundary>
    [[nodiscard]] bool needs_rebuild(const ParticleStore&, const Boundary&) const noexcept {
        return true;
    }
    template <class Boundary>
    void build(const ParticleStore& p, const Boundary& boundary, const PairCutoff& cutoff) {
        const auto n = static_cast<ParticleStore::Index>(p.total_count());
        builder_.clear();
        for (ParticleStore::Index i = 0; i < n; ++i)
            for (ParticleStore::Index j = i + 1; j < n; ++j)
                if (detail::listed_pair(p, cutoff, 0.0, i, j,
                                        boundary.minimum_image(p.position(i) - p.position(j))))
                    builder_.add(i, j);
        builder_.assemble(p.owned_count(), list_);
        ++builds_;
    }
    [[nodiscard]] const HalfPairList& pairs() const noexcept { return list_; }
    [[nodiscard]] std::size_t build_count() const noexcept { return builds_; }

private:
    HalfPairList list_;
    detail::HalfListAssembler builder_;
    std::size_t builds_ = 0;
};

} // namespace asperity::dem
