#pragma once
// Verlet list with skin: the pairs closer than R_i + R_j + range + skin, found with linked
// cells, kept until some particle has moved more than skin / 2 since the build (then two
// particles may have closed the skin and a rebuild is due). The displacement check runs every
// step (O(N), minimum image, so wrapping across a periodic face is no displacement).
#include "asperity/core/error.hpp"
#include "asperity/core/parallel.hpp"
#include "asperity/dem/neighbour/concepts.hpp"
#include "asperity/dem/neighbour/detail/cell_grid.hpp"

#include <algorithm>
#include <atomic>
#include <vector>

namespace asperity::dem {

class VerletList {
public:
    /// skin [m], > 0 (a typical choice is 0.1 d).
    explicit VerletList(double skin = 0.0) : skin_(skin) {}

    [[nodiscard]] double skin() const noexcept { return skin_; }

    /// `parts` (parallel::for_each_part: one particle range per OpenMP thread; the Simulation
    /// passes its force blocks', so each core reads the positions it has just written) splits
    /// the check; the answer does not depend on it.
    template <class Boundary>
    [[nodiscard]] bool needs_rebuild(const ParticleStore& p, const Boundary& boundary,
                                     parallel::Parts parts = {}) const {
        if (outdated(p))
            return true;
        std::atomic<bool> moved{false};
        parallel::for_each_part(parts, reference_.size(),
                                [&](std::size_t, std::size_t begin, std::size_t end) {
                                    if (moved_beyond(p, boundary, begin, end, &moved))
                                        moved.store(true, std::memory_order_relaxed);
                                });
        return moved.load(std::memory_order_relaxed);
    }
    /// needs_rebuild in two halves, for a caller that checks the particles range by range
    /// where it has just moved them (the Simulation, in its drift): whether the list was never
    /// built or the store's layout changed since, and whether a particle in [begin, end)
    /// moved more than skin / 2 since the build (valid only when not outdated).
    [[nodiscard]] bool outdated(const ParticleStore& p) const noexcept {
        return builds_ == 0 || p.layout_version() != layout_version_ ||
               p.total_count() != reference_.size();
    }
    template <class Boundary>
    [[nodiscard]] bool moved_beyond(const ParticleStore& p, const Boundary& boundary,
                                    std::size_t begin, std::size_t end) const {
        return moved_beyond(p, boundary, begin, end, nullptr);
    }

    /// Builds the list; with threads > 1 (and OpenMP) the pair search is split over the
    /// threads, the list is the same for any thread count.
    template <class Boundary>
    void build(const ParticleStore& p, const Boundary& boundary, const PairCutoff& cutoff,
               std::size_t threads = 1) {
        if (!(skin_ > 0.0))
            check::positive("VerletList skin", skin_, "m");
        grid_.find_pairs(p, boundary, cutoff, skin_, builder_, threads);
        builder_.assemble(p.owned_count(), list_);
        reference_.assign(p.positions().begin(), p.positions().begin() + p.total_count());
        layout_version_ = p.layout_version();
        ++builds_;
    }
    [[nodiscard]] const HalfPairList& pairs() const noexcept { return list_; }
    [[nodiscard]] std::size_t build_count() const noexcept { return builds_; }
    /// Positions [m] at the last build (checkpoints rebuild the same list from them).
    [[nodiscard]] const std::vector<Vec3>& reference_positions() const noexcept {
        return reference_;
    }
    [[nodiscard]] std::size_t bytes() const noexcept {
        return list_.bytes() + grid_.bytes() + builder_.bytes() +
               reference_.capacity() * sizeof(Vec3);
    }

private:
    // Whether a particle in [begin, end) moved more than skin / 2 since the build, scanned
    // in chunks with a branch-free maximum of the plain |x - x_0|^2. The minimum image never
    // lengthens a displacement and leaves one below skin / 2 (< half the box) unchanged, so a
    // chunk whose plain maximum is within the limit is done; only a chunk beyond it (a
    // particle moved far, or one wrapped across a periodic face) is checked with the minimum
    // image: the same answer as checking every particle's minimum image. Stops at the first
    // particle beyond the limit, or once another thread has found one (`stop`).
    template <class Boundary>
    bool moved_beyond(const ParticleStore& p, const Boundary& boundary, std::size_t begin,
                      std::size_t end, const std::atomic<bool>* stop) const {
        constexpr std::size_t chunk = 256;
        const double limit = 0.25 * skin_ * skin_; // (skin / 2)^2
        const Vec3* x = p.positions().data();
        const Vec3* x0 = reference_.data();
        for (std::size_t b = begin; b < end; b += chunk) {
            const std::size_t e = std::min(end, b + chunk);
            double worst = 0.0;
            for (std::size_t i = b; i < e; ++i)
                worst = std::max(worst, (x[i] - x0[i]).squaredNorm());
            if (worst > limit)
                for (std::size_t i = b; i < e; ++i)
                    if (boundary.minimum_image(x[i] - x0[i]).squaredNorm() > limit)
                        return true;
            if (stop != nullptr && stop->load(std::memory_order_relaxed))
                return false;
        }
        return false;
    }

    double skin_;
    HalfPairList list_;
    detail::CellGrid grid_;
    detail::HalfListAssembler builder_;
    std::vector<Vec3> reference_;
    std::uint64_t layout_version_ = 0;
    std::size_t builds_ = 0;
};

} // namespace asperity::dem
