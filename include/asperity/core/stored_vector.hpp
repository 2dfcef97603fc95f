#pragma once
// A 3-vector as a contact law's state stores it. Eigen's Vec3 is not trivially copyable, which
// every law's state must be (the engine copies and swaps history in bulk), so a state keeps a
// plain x, y, z and converts at the edges of its evaluate().
#include "asperity/core/inline.hpp"
#include "asperity/core/vector.hpp"

#include <array>

namespace asperity {

/// x, y, z of a vector held in a law's state (same unit as the vector it stores).
using StoredVec3 = std::array<double, 3>;

[[nodiscard]] ASPERITY_HOT_INLINE Vec3 to_vec3(const StoredVec3& v) noexcept {
    return {v[0], v[1], v[2]};
}
[[nodiscard]] ASPERITY_HOT_INLINE StoredVec3 to_stored(const Vec3& v) noexcept {
    return {v.x(), v.y(), v.z()};
}
/// -v: a vector of i relative to j seen from j (what a state's swapped() does to it).
[[nodiscard]] constexpr StoredVec3 negated(const StoredVec3& v) noexcept {
    return {-v[0], -v[1], -v[2]};
}

} // namespace asperity
