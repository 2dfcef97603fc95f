#pragma once
// Linked cells rebuilt every step without skin: O(N), no memory of the last step. Cheaper than
// a Verlet list when particles move a skin's worth every few steps (granular gas); see
// detail/cell_grid.hpp for the binning of polydisperse packings.
#include "asperity/dem/neighbour/concepts.hpp"
#include "asperity/dem/neighbour/detail/cell_grid.hpp"

namespace asperity::dem {

class CellList {
public:
    [[nodiscard]] static constexpr double skin() noexcept { return 0.0; }
    template <class Boundary>
    [[nodiscard]] bool needs_rebuild(const ParticleStore&, const Boundary&) const noexcept {
        return true;
    }
    /// Builds the list; with threads > 1 (and OpenMP) the pair search is split over the
    /// threads, the list is the same for any thread count.
    template <class Boundary>
    void build(const ParticleStore& p, const Boundary& boundary, const PairCutoff& cutoff,
               std::size_t threads = 1) {
        grid_.find_pairs(p, boundary, cutoff, 0.0, builder_, threads);
        builder_.assemble(p.owned_count(), list_);
        ++builds_;
    }
    [[nodiscard]] const HalfPairList& pairs() const noexcept { return list_; }
    [[nodiscard]] std::size_t build_count() const noexcept { return builds_; }
    [[nodiscard]] std::size_t bytes() const noexcept {
        return list_.bytes() + grid_.bytes() + builder_.bytes();
    }

private:
    HalfPairList list_;
    detail::CellGrid grid_;
    detail::HalfListAssembler builder_;
    std::size_t builds_ = 0;
};

} // namespace asperity::dem
