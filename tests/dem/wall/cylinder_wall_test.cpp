// Cylinder wall: nearest point, reach, inside/outside, and the velocity of a spinning wall.
#include "asperity/dem/wall/cylinder_wall.hpp"

#include <doctest/doctest.h>

#include <vector>

using namespace asperity;
using namespace asperity::dem;

static_assert(SurfaceWall<CylinderWall>);

namespace {
std::vector<WallContactPoint> contacts(const CylinderWall& w, const Vec3& x, double reach) {
    std::vector<WallContactPoint> out;
    w.for_each_contact(x, reach, [&](const WallContactPoint& c) { out.push_back(c); });
    return out;
}
} // namespace

TEST_CASE("inside a spinning drum: nearest point on the mantle, wall speed Omega R_c") {
    const double rc = 0.05, omega = 2.0;
    CylinderWall drum(Vec3::Zero(), Vec3::UnitY(), rc, CylinderWall::Side::inside, 1, omega);
    // A particle centre 1 mm inside the mantle, below the axis, anywhere along the axis.
    const auto c = contacts(drum, Vec3(0, 0.3, -(rc - 1e-3)), 2e-3);
    REQUIRE(c.size() == 1);
    CHECK(c[0].point.isApprox(Vec3(0, 0.3, -rc)));
    // omega y x (0, 0, -rc) = omega (-rc) (y x z) = -omega rc x.
    CHECK(c[0].velocity.isApprox(Vec3(-omega * rc, 0, 0)));
    CHECK(c[0].angular_velocity.isApprox(Vec3(0, omega, 0)));
    CHECK(contacts(drum, Vec3(0, 0, -(rc - 3e-3)), 2e-3).empty()); // out of reach
    CHECK(contacts(drum, Vec3(0, 0, -(rc + 1e-3)), 2e-3).empty()); // behind the wall
}

TEST_CASE("outside a translating rod") {
    CylinderWall rod(Vec3::Zero(), Vec3(0, 0, 2), 0.01, CylinderWall::Side::outside, 0, 0.0,
                     Vec3(0.1, 0, 0));
    rod.move_to(0.5);
    const auto c = contacts(rod, Vec3(0.05 + 0.0105, 0, 0.2), 1e-3);
    REQUIRE(c.size() == 1);
    CHECK(c[0].point.isApprox(Vec3(0.06, 0, 0.2)));
    CHECK(c[0].velocity.isApprox(Vec3(0.1, 0, 0)));
    CHECK_THROWS_AS(CylinderWall(Vec3::Zero(), Vec3::Zero(), 1.0, CylinderWall::Side::inside, 0),
                    InvalidParameter);
    CHECK_THROWS_AS(CylinderWall(Vec3::Zero(), Vec3::UnitZ(), 0.0, CylinderWall::Side::inside, 0),
                    InvalidParameter);
}

TEST_CASE("a cylinder comes closer to a fixed point by its axis speed, never by its spin") {
    static_assert(BoundedApproachWall<CylinderWall>);
    const CylinderWall drum(Vec3::Zero(), Vec3::UnitY(), 0.05, CylinderWall::Side::inside, 0, 10.0);
    CHECK(drum.approach_bound(1.0) == 0.0);
    const CylinderWall rod(Vec3::Zero(), Vec3::UnitZ(), 0.01, CylinderWall::Side::outside, 0, 0.0,
                           Vec3(3, 0, 4));
    CHECK(rod.approach_bound(0.5) == doctest::Approx(2.5));
}
