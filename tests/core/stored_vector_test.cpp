// StoredVec3: the round trip to Vec3 is exact and negated() flips every component, so a swapped
// state sees the vector of j relative to i.
#include "asperity/core/stored_vector.hpp"

#include <doctest/doctest.h>

#include <type_traits>

using namespace asperity;

TEST_CASE("StoredVec3 is trivially copyable and converts to and from Vec3 exactly") {
    static_assert(std::is_trivially_copyable_v<StoredVec3>);
    const Vec3 v(1.25, -3.5e-7, 9.0e12);
    const StoredVec3 s = to_stored(v);
    CHECK(s[0] == 1.25);
    CHECK(s[1] == -3.5e-7);
    CHECK(s[2] == 9.0e12);
    CHECK(to_vec3(s) == v);
}

TEST_CASE("negated flips every component") {
    constexpr StoredVec3 s{1.0, -2.0, 0.5};
    constexpr StoredVec3 n = negated(s);
    static_assert(n[0] == -1.0 && n[1] == 2.0 && n[2] == -0.5);
    CHECK(to_vec3(negated(s)) == -to_vec3(s));
}
