// RollingAndTwisting<R, T> is itself a RollingLaw whose torque, energy and dissipation are the
// sums of its parts, each with its own history.
#include "asperity/dem/contact/rolling/epsd_rolling.hpp"
#include "asperity/dem/contact/rolling/no_rolling_resistance.hpp"
#include "asperity/dem/contact/rolling/rolling_and_twisting.hpp"
#include "asperity/dem/contact/rolling/twisting_spring.hpp"

#include <doctest/doctest.h>

using namespace asperity;
using namespace asperity::dem;

using Resistance = RollingAndTwisting<EpsdRolling, TwistingSpring>;
static_assert(RollingLaw<Resistance>);
static_assert(RollingLaw<RollingAndTwisting<Resistance, NoRollingResistance>>);
static_assert(sizeof(RollingAndTwisting<EpsdRolling, NoRollingResistance>::state) ==
              sizeof(EpsdRolling::state));

TEST_CASE("rolling and twisting torques, energies and dissipation add, histories stay apart") {
    Resistance::params p{EpsdRolling::from_stiffness(0.05, 1e5, 1e-7),
                         TwistingSpring::from_stiffness(0.2, 1e5, 1e-9)};
    ContactGeometry g;
    g.normal = Vec3(0.0, 0.6, 0.8);
    g.effective_radius = 0.5e-3;
    g.relative_angular_velocity = Vec3(2.0, 0.0, 0.0) + 1.5 * g.normal;
    g.dt = 1e-5;
    NormalResult normal;
    normal.contact_radius = 5e-5;
    normal.in_contact = true;
    Resistance::state both;
    EpsdRolling::state rolling_only;
    TwistingSpring::state twisting_only;
    for (int n = 0; n < 300; ++n) {
        const RollingResult sum = Resistance::evaluate(p, g, normal, 0.8, both);
        const RollingResult r = EpsdRolling::evaluate(p.rolling, g, normal, 0.8, rolling_only);
        const RollingResult t = TwistingSpring::evaluate(p.twisting, g, normal, 0.8, twisting_only);
        REQUIRE((sum.torque - r.torque - t.torque).norm() == 0.0);
        REQUIRE(sum.elastic_energy == r.elastic_energy + t.elastic_energy);
        REQUIRE(sum.dissipated == r.dissipated + t.dissipated);
    }
    CHECK(both.twisting.angle == twisting_only.angle);
    CHECK(to_vec3(both.rolling.angle) == to_vec3(rolling_only.angle));
    // Both parts were loaded (else the sums above would hold trivially for a dropped part).
    CHECK(twisting_only.angle > 0.0);
    CHECK(to_vec3(rolling_only.angle).norm() > 0.0);
}
