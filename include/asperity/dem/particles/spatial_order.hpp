#pragma once
// Spatial re-sorting: particles close in space become close in memory, so the neighbour loop
// reads partners from cache. The order is the Morton (Z-order) curve through cells of a given
// size; ParticleStore::reorder applies it (every field follows) and the contact history is
// re-attached by particle id afterwards (ContactHistory).
#include "asperity/core/error.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace asperity::dem {

namespace detail {
// Spreads the low 21 bits of v so that two zero bits separate each (3-D Morton interleave).
[[nodiscard]] constexpr std::uint64_t spread_bits(std::uint64_t v) noexcept {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}
} // namespace detail

/// Morton key of cell (a, b, c): bits interleaved as ...c1b1a1c0b0a0.
[[nodiscard]] constexpr std::uint64_t morton_key(std::uint64_t a, std::uint64_t b,
                                                 std::uint64_t c) noexcept {
    return detail::spread_bits(a) | detail::spread_bits(b) << 1 | detail::spread_bits(c) << 2;
}

/// Slabs for morton_order: `count` slabs of about equal particle numbers along `axis` (0, 1, 2).
struct Slabs {
    std::size_t count = 1;
    int axis = 2;
};

/// The permutation that sorts the owned particles along the Morton curve of cells of edge
/// `cell_size` [m] (> 0; the typical particle diameter is a good choice). With slabs.count > 1
/// the order is slab-major (slab 0 first, Morton order within each slab): the Simulation cuts
/// its force blocks into consecutive index ranges, and slabs give those one flat interface
/// each, where a cut through the Morton curve alone has a ragged one (the 30 600 bed: 3 413
/// particles read across the cut, against ~1 000 estimated for a plane). Ties keep the current
/// order, so the result is deterministic.
[[nodiscard]] inline std::vector<ParticleStore::Index>
morton_order(const ParticleStore& p, double cell_size, Slabs slabs = {}) {
    check::positive("cell_size", cell_size, "m");
    check::in_range("Slabs::axis", slabs.axis, 0, 2);
    const std::size_t n = p.owned_count();
    std::vector<ParticleStore::Index> order(n);
    if (n == 0)
        return order;
    Vec3 lo = p.position(0);
    for (ParticleStore::Index i = 1; i < n; ++i)
        lo = lo.cwiseMin(p.position(i));
    // Slab boundaries: the coordinates of every (n / count)-th particle along the axis (no
    // extra arrays for one slab: the sort's peak memory is part of the per-particle budget).
    std::vector<double> bounds;
    if (slabs.count > 1) {
        std::vector<double> along(n);
        for (ParticleStore::Index i = 0; i < n; ++i)
            along[i] = p.position(i)[slabs.axis];
        for (std::size_t s = 1; s < slabs.count; ++s) {
            const auto kth = along.begin() + static_cast<std::ptrdiff_t>(n * s / slabs.count);
            std::nth_element(along.begin(), kth, along.end());
            bounds.push_back(*kth);
        }
        std::sort(bounds.begin(), bounds.end());
    }
    struct Keyed { // 16 bytes; ordered by slab, then curve, then current index
        std::uint64_t key;
        std::uint32_t slab;
        ParticleStore::Index index;
        bool operator<(const Keyed& o) const noexcept {
            return slab != o.slab ? slab < o.slab : key != o.key ? key < o.key : index < o.index;
        }
    };
    std::vector<Keyed> keyed(n);
    for (ParticleStore::Index i = 0; i < n; ++i) {
        const Vec3 x = p.position(i);
        const Vec3 c = (x - lo) / cell_size;
        const auto slab = static_cast<std::uint32_t>(
            std::upper_bound(bounds.begin(), bounds.end(), x[slabs.axis]) - bounds.begin());
        keyed[i] = {morton_key(static_cast<std::uint64_t>(c.x()), static_cast<std::uint64_t>(c.y()),
                               static_cast<std::uint64_t>(c.z())),
                    slab, i};
    }
    std::sort(keyed.begin(), keyed.end());
    for (std::size_t k = 0; k < n; ++k)
        order[k] = keyed[k].index;
    return order;
}

} // namespace asperity::dem
