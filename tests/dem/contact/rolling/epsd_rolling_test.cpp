// EPSD rolling resistance: elastic M = -k_r theta with k_r = k_t R*^2 and energy 1/2 k_r theta^2,
// then capped at mu_r R* F_n with truncation (elastic unloading on reversal), viscous part,
// tangent-plane rotation of the stored angle.
#include "asperity/dem/contact/rolling/epsd_rolling.hpp"

#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace asperity;
using namespace asperity::dem;
using asperity::testing::relative;

static_assert(RollingLaw<EpsdRolling>);

namespace {

constexpr double mu_r = 0.05;
constexpr double k_t = 1.0e5;    // N/m
constexpr double f_n = 1.0;      // N
constexpr double r_eff = 0.5e-3; // R* of radii 0.75 mm and 1.5 mm
constexpr double omega = 2.0;    // rad/s
constexpr double dt = 1e-5;      // s: 2e-5 rad per step

ContactGeometry rolling_about_x(double rate) {
    ContactGeometry g;
    g.normal = Vec3::UnitZ();
    g.effective_radius = effective_radius(0.75e-3, 1.5e-3); // = 0.5 mm
    g.relative_angular_velocity = Vec3(rate, 0.0, 0.0);
    g.dt = dt;
    return g;
}

} // namespace

TEST_CASE("EPSD is elastic with k_r = k_t R*^2 and stores 1/2 k_r theta^2 before the cap") {
    const auto p = EpsdRolling::from_stiffness(mu_r, k_t);
    EpsdRolling::state s;
    const double k_r = k_t * r_eff * r_eff; // 0.025 N m/rad; cap 2.5e-5 N m at theta = 1e-3
    REQUIRE(rolling_about_x(0).effective_radius == relative(r_eff, 1e-15));
    for (int n = 1; n <= 49; ++n) {
        const RollingResult r = EpsdRolling::evaluate(p, rolling_about_x(omega), {}, f_n, s);
        const double theta = n * omega * dt;
        REQUIRE(r.torque.x() == relative(-k_r * theta, 1e-12));
        REQUIRE(r.elastic_energy == relative(0.5 * k_r * theta * theta, 1e-12));
        REQUIRE(r.dissipated == 0.0);
    }
}

TEST_CASE("EPSD caps the torque at mu_r R* F_n and unloads elastically on reversal") {
    const auto p = EpsdRolling::from_stiffness(mu_r, k_t);
    EpsdRolling::state s;
    const double k_r = k_t * r_eff * r_eff;
    const double cap = mu_r * r_eff * f_n;
    RollingResult r;
    double dissipated = 0.0;
    for (int n = 0; n < 150; ++n) {
        r = EpsdRolling::evaluate(p, rolling_about_x(omega), {}, f_n, s);
        dissipated += r.dissipated;
    }
    CHECK(r.torque.x() == relative(-cap, 1e-14));
    CHECK(r.elastic_energy == relative(cap * cap / (2 * k_r), 1e-13));
    // The cap is reached at step 50 (theta = 1e-3 rad): 100 steps at the limit, each
    // dissipating the rolling work cap * omega dt, 5e-8 J in all (the truncated trial energy
    // would add 1/2 k_r (omega dt)^2 a step, 1e-2 of it); the step where the cap is crossed
    // moves it by less than 1e-2 of one step's work.
    CHECK(dissipated == relative(100 * cap * omega * dt, 1e-4));
    for (int n = 1; n <= 99; ++n) {
        r = EpsdRolling::evaluate(p, rolling_about_x(-omega), {}, f_n, s);
        // Passes through zero at n = 50: the tolerance is in units of the cap.
        REQUIRE(r.torque.x() ==
                doctest::Approx(-cap + k_r * n * omega * dt).epsilon(1e-10).scale(cap));
    }
    r = EpsdRolling::evaluate(p, rolling_about_x(-omega), {}, f_n, s);
    r = EpsdRolling::evaluate(p, rolling_about_x(-omega), {}, f_n, s);
    CHECK(r.torque.x() == relative(cap, 1e-14));
}

TEST_CASE("EPSD viscous part, twist insensitivity and rotation of the stored angle") {
    const double c_r = 1e-6; // N m s/rad
    const auto p = EpsdRolling::from_stiffness(mu_r, k_t, c_r);
    EpsdRolling::state s;
    const double k_r = k_t * r_eff * r_eff;
    ContactGeometry g = rolling_about_x(omega);
    g.relative_angular_velocity.z() = 50.0; // twist about n: not rolling
    RollingResult r = EpsdRolling::evaluate(p, g, {}, f_n, s);
    CHECK(r.torque.x() == relative(-k_r * omega * dt - c_r * omega, 1e-14));
    CHECK(r.torque.z() == 0.0);
    CHECK(r.dissipated == relative(c_r * omega * omega * dt, 1e-14));
    const double stored = to_vec3(s.angle).norm();
    g.relative_angular_velocity = Vec3::Zero();
    g.normal = Vec3(0.0, std::sin(0.2), std::cos(0.2)); // pair turned about x: theta stays put
    r = EpsdRolling::evaluate(p, g, {}, f_n, s);
    CHECK(to_vec3(s.angle).norm() == relative(stored, 1e-14));
    g.normal = Vec3(std::sin(0.2), 0.0, std::cos(0.2)); // turned about y: theta turns with it
    r = EpsdRolling::evaluate(p, g, {}, f_n, s);
    CHECK(std::abs(to_vec3(s.angle).dot(g.normal)) < 1e-15 * stored);
    CHECK(r.torque.norm() == relative(k_r * stored, 1e-14));
}

TEST_CASE("EPSD rejects invalid parameters, naming them") {
    CHECK_THROWS_WITH_AS(EpsdRolling::from_stiffness(-1.0, k_t),
                         doctest::Contains("'rolling_friction'"), InvalidParameter);
    CHECK_THROWS_WITH_AS(EpsdRolling::from_stiffness(mu_r, 0.0),
                         doctest::Contains("'tangential_stiffness'"), InvalidParameter);
    CHECK_THROWS_WITH_AS(EpsdRolling::from_stiffness(mu_r, k_t, -1.0),
                         doctest::Contains("'viscous_damping'"), InvalidParameter);
}
