// History spring with Coulomb cap (1.12, 1.13, 1.15): elastic loading, sliding at exactly mu F_n,
// Cundall-Strack truncation (the reversal path), tangent-plane rotation, damping and energies.
#include "asperity/dem/contact/tangential/history_spring.hpp"

#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace asperity;
using namespace asperity::dem;
using asperity::testing::relative;

static_assert(TangentialLaw<HistorySpring>);

namespace {

constexpr double k_t = 2.0e5; // N/m
constexpr double mu = 0.4;
constexpr double f_n = 1.5;    // N
constexpr double speed = 0.01; // m/s
constexpr double dt = 1e-6;    // s: each step moves 1e-8 m, K_t * 1e-8 = 2e-3 N

ContactGeometry sliding_along_x(double velocity) {
    ContactGeometry g;
    g.normal = Vec3::UnitZ();
    g.sliding_velocity = Vec3(velocity, 0.0, 0.0);
    g.dt = dt;
    return g;
}

TangentialResult step(HistorySpring::state& s, double velocity, double normal_force = f_n,
                      double damping = 0.0) {
    return HistorySpring::evaluate(HistorySpring::from_stiffness(k_t, mu),
                                   sliding_along_x(velocity), NormalResult{}, normal_force, damping,
                                   s);
}

} // namespace

TEST_CASE(
    "before sliding the force is -K_t s with s the integrated sliding velocity (1.12, 1.13)") {
    HistorySpring::state s;
    TangentialResult r;
    for (int n = 1; n <= 100; ++n) {
        r = step(s, speed);
        const double travel = n * speed * dt;
        // Exact up to the round-off of summing n increments.
        REQUIRE(r.force.x() == relative(-k_t * travel, 1e-12));
        REQUIRE_FALSE(r.sliding);
        REQUIRE(r.dissipated == 0.0);
    }
    CHECK(r.force.y() == 0.0);
    CHECK(r.force.z() == 0.0);
    CHECK(r.elastic_energy == relative(0.5 * k_t * std::pow(100 * speed * dt, 2), 1e-12));
}

TEST_CASE("sliding force is exactly mu F_n; the spring is truncated and unloads from the limit") {
    HistorySpring::state s;
    const double limit = mu * f_n; // 0.6 N, reached after 300 steps
    double slip_work = 0.0;
    TangentialResult r;
    for (int n = 0; n < 1000; ++n) {
        r = step(s, speed);
        slip_work += r.dissipated;
    }
    CHECK(r.sliding);
    CHECK(r.force.norm() == relative(limit, 1e-14));
    CHECK(r.force.x() < 0.0);
    // Truncated spring: |K_t s| = mu F_n, so the stored energy is mu^2 F_n^2 / (2 K_t).
    CHECK(to_vec3(s.displacement).norm() == relative(limit / k_t, 1e-14));
    CHECK(r.elastic_energy == relative(limit * limit / (2 * k_t), 1e-13));
    // 700 steps of sliding at the limit: the work mu F_n * slip = 4.2e-6 J that the bodies do
    // against the force they feel. The truncated trial energy would add 1/2 K_t (v dt)^2 per
    // step (1.67e-3 relative, which this tolerance rejects); a cap 1 % off is 1e-2.
    CHECK(slip_work == relative(limit * 700 * speed * dt, 1e-6));

    // Reversal: elastic unloading from -mu F_n with slope K_t, reaching +mu F_n after a travel
    // of 2 mu F_n / K_t (600 steps). The untruncated reading of (1.15) would instead stay at
    // the limit until 700 extra steps of slip had been unwound.
    for (int n = 1; n <= 599; ++n) {
        r = step(s, -speed);
        REQUIRE_FALSE(r.sliding);
        // Passes through zero at n = 300: the tolerance is in units of the limit.
        REQUIRE(r.force.x() ==
                doctest::Approx(-limit + k_t * n * speed * dt).epsilon(1e-10).scale(limit));
    }
    r = step(s, -speed);
    r = step(s, -speed);
    CHECK(r.sliding);
    CHECK(r.force.x() == relative(limit, 1e-14));
}

TEST_CASE("the spring stays tangent and keeps its magnitude when the normal rotates") {
    HistorySpring::state s;
    for (int n = 0; n < 100; ++n)
        (void)step(s, speed);
    const double stored = to_vec3(s.displacement).norm();
    const auto p = HistorySpring::from_stiffness(k_t, mu);
    ContactGeometry g;
    g.dt = dt;
    // The pair turns by 0.3 rad about y in 30 steps with no sliding.
    for (int n = 1; n <= 30; ++n) {
        g.normal = Vec3(std::sin(0.01 * n), 0.0, std::cos(0.01 * n));
        const TangentialResult r = HistorySpring::evaluate(p, g, NormalResult{}, f_n, 0.0, s);
        REQUIRE(std::abs(r.force.dot(g.normal)) < 1e-15 * r.force.norm());
        REQUIRE(r.force.norm() == relative(k_t * stored, 1e-14));
    }
    // The spring turned with the contact: it points along the rotated x axis.
    CHECK(to_vec3(s.displacement).normalized().dot(Vec3(std::cos(0.3), 0, -std::sin(0.3))) ==
          relative(1.0, 1e-14));
}

TEST_CASE("tangential damping adds -eta_t v_s but never lifts the force above mu F_n") {
    HistorySpring::state s;
    const double eta = 10.0; // N s/m: eta v = 0.1 N
    TangentialResult r = step(s, speed, f_n, eta);
    CHECK(r.force.x() == relative(-k_t * speed * dt - eta * speed, 1e-14));
    CHECK(r.dissipated == relative(eta * speed * speed * dt, 1e-14));
    // A dashpot force beyond the limit is cut to mu F_n; the spring, below its limit, is kept.
    HistorySpring::state t;
    r = step(t, speed, f_n, 1000.0);
    CHECK(r.sliding);
    CHECK(r.force.norm() == relative(mu * f_n, 1e-14));
    CHECK(to_vec3(t.displacement).x() == relative(speed * dt, 1e-14));
    CHECK(r.dissipated > 0.0);
}

TEST_CASE("no Coulomb friction in tension; swapping i and j flips force and history") {
    HistorySpring::state s;
    const TangentialResult tension = step(s, speed, -0.2);
    CHECK(tension.force.norm() == 0.0);
    CHECK(to_vec3(s.displacement).norm() == 0.0);

    HistorySpring::state ij, ji;
    const auto p = HistorySpring::from_stiffness(k_t, mu);
    ContactGeometry g = sliding_along_x(speed);
    g.normal = Vec3(0.6, 0.0, 0.8);
    g.sliding_velocity = Vec3(0.8, 0.3, -0.6) * speed;
    ContactGeometry swapped = g;
    swapped.normal = -g.normal;
    swapped.sliding_velocity = -g.sliding_velocity;
    for (int n = 0; n < 400; ++n) {
        const TangentialResult a = HistorySpring::evaluate(p, g, {}, f_n, 0.0, ij);
        const TangentialResult b = HistorySpring::evaluate(p, swapped, {}, f_n, 0.0, ji);
        REQUIRE((a.force + b.force).norm() == 0.0);
    }
    CHECK((to_vec3(ij.displacement) + to_vec3(ji.displacement)).norm() == 0.0);
}

TEST_CASE("history spring rejects invalid parameters, naming them") {
    CHECK_THROWS_WITH_AS(HistorySpring::from_stiffness(0.0, 0.3), doctest::Contains("'k_t'"),
                         InvalidParameter);
    CHECK_THROWS_WITH_AS(HistorySpring::from_stiffness(1e5, -0.1),
                         doctest::Contains("'friction_coefficient'"), InvalidParameter);
}
