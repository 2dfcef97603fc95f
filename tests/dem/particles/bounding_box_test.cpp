#include "asperity/dem/particles/bounding_box.hpp"

#include <doctest/doctest.h>

#include <vector>

using namespace asperity;
using namespace asperity::dem;

TEST_CASE("bounding_box is the smallest box around the centres") {
    const std::vector<Vec3> x{Vec3(1, -2, 3), Vec3(-4, 5, 0.5), Vec3(2, 0, -6)};
    const BoundingBox box = bounding_box(x);
    CHECK(box.lo == Vec3(-4, -2, -6));
    CHECK(box.hi == Vec3(2, 5, 3));
    const BoundingBox one = bounding_box(std::span(x).first(1));
    CHECK(one.lo == x[0]);
    CHECK(one.hi == x[0]);
}
