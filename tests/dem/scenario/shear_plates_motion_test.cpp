// Plate motions of the shear cell against hand-integrated values: Sliding keeps its position
// continuous when its velocity changes; SlidingFreeAxis adds the sliding to a free axis whose
// symplectic Euler fall under gravity alone is v_k = -g k dt, s_k = -g dt^2 k (k + 1) / 2.
#include "asperity/dem/scenario/shear_plates_motion.hpp"

#include <doctest/doctest.h>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::dem::scenario;

TEST_CASE("sliding changes velocity without a jump") {
    Sliding s;
    const WallLoad none;
    s.advance(1.0, 1.0, none, 1.0, Vec3::Zero());
    CHECK(s.displacement() == Vec3::Zero());
    s.set_velocity(Vec3(1, 0, 0));
    s.advance(2.0, 1.0, none, 1.0, Vec3::Zero());
    CHECK(s.displacement().isApprox(Vec3(1, 0, 0)));
    s.set_velocity(Vec3(0, 2, 0));
    s.advance(4.0, 2.0, none, 1.0, Vec3::Zero());
    CHECK(s.displacement().isApprox(Vec3(1, 4, 0)));
    CHECK(s.pose().velocity == Vec3(0, 2, 0));
    Sliding copy;
    copy.restore_checkpoint_state(s.checkpoint_state());
    CHECK(copy.checkpoint_state() == s.checkpoint_state());
    CHECK_THROWS_AS(copy.restore_checkpoint_state(std::vector<double>(3, 0.0)), InvalidParameter);
}

TEST_CASE("the top plate slides and falls freely along z") {
    const double g = 9.81, dt = 1e-4, mass = 2e-3;
    SlidingFreeAxis top(Vec3(0, 0, 2), 0.0, mass);
    top.set_velocity(Vec3(0.12, 0, 0));
    const WallLoad none;
    const int k = 50;
    for (int i = 1; i <= k; ++i)
        top.advance(i * dt, dt, none, 1.0, Vec3(0, 0, -g));
    const RigidPose p = top.pose();
    CHECK(p.velocity.x() == doctest::Approx(0.12).epsilon(1e-14));
    CHECK(p.velocity.z() == doctest::Approx(-g * k * dt).epsilon(1e-12));
    CHECK(p.displacement.x() == doctest::Approx(0.12 * k * dt).epsilon(1e-12));
    CHECK(p.displacement.z() == doctest::Approx(-g * dt * dt * k * (k + 1) / 2.0).epsilon(1e-12));
    CHECK(top.normal().position() == p.displacement.z());
    SlidingFreeAxis copy(Vec3::UnitZ(), 0.0, mass);
    copy.restore_checkpoint_state(top.checkpoint_state());
    CHECK(copy.checkpoint_state() == top.checkpoint_state());
    CHECK(copy.pose().displacement == p.displacement);
    CHECK_THROWS_WITH_AS(top.set_velocity(Vec3(0.1, 0, 0.01)),
                         doctest::Contains("along the free axis"), InvalidParameter);
}
