#include "asperity/dem/wall/plane_wall.hpp"

#include <doctest/doctest.h>

#include <vector>

using namespace asperity;
using namespace asperity::dem;

static_assert(SurfaceWall<PlaneWall> && Wall<PlaneWall> && !ParticleWall<PlaneWall>);

TEST_CASE("a plane reports the foot point of particles in front of it within reach") {
    PlaneWall wall(Vec3(0, 0, 1), Vec3(0, 0, 2), 3, Vec3(0.1, 0, 0));
    CHECK(wall.type() == 3);
    CHECK(wall.normal() == Vec3(0, 0, 1));
    std::vector<WallContactPoint> seen;
    const auto sink = [&](const WallContactPoint& c) { seen.push_back(c); };
    wall.for_each_contact(Vec3(2, 3, 1.4), 0.5, sink);
    REQUIRE(seen.size() == 1);
    CHECK(seen[0].point == Vec3(2, 3, 1));
    CHECK(seen[0].velocity == Vec3(0.1, 0, 0));
    wall.for_each_contact(Vec3(2, 3, 1.6), 0.5, sink); // beyond reach
    wall.for_each_contact(Vec3(2, 3, 0.9), 0.5, sink); // behind the wall
    CHECK(seen.size() == 1);
    wall.move_to(2.0);
    CHECK(wall.point() == Vec3(0.2, 0, 1));
    CHECK_THROWS_AS(PlaneWall(Vec3::Zero(), Vec3::Zero(), 0), InvalidParameter);
}

TEST_CASE("a plane comes closer to a fixed point only by its speed along the normal") {
    const PlaneWall wall(Vec3::Zero(), Vec3(0, 0, 2), 0, Vec3(3, 0, -0.5));
    static_assert(BoundedApproachWall<PlaneWall>);
    CHECK(wall.approach_bound(2.0) == doctest::Approx(1.0));
    CHECK(PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0, Vec3(3, 4, 0)).approach_bound(2.0) == 0.0);
}
