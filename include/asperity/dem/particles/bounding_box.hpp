#pragma once
// The smallest axis-aligned box around a set of particle centres: the extent the spatial
// re-sort, its layer axis and the cell grid are sized from.
#include "asperity/core/vector.hpp"

#include <span>

namespace asperity::dem {

struct BoundingBox {
    Vec3 lo, hi; ///< [m]
};

/// The box around the centres x (not empty) [m].
[[nodiscard]] inline BoundingBox bounding_box(std::span<const Vec3> x) noexcept {
    BoundingBox box{x[0], x[0]};
    for (const Vec3& c : x.subspan(1)) {
        box.lo = box.lo.cwiseMin(c);
        box.hi = box.hi.cwiseMax(c);
    }
    return box;
}

} // namespace asperity::dem
