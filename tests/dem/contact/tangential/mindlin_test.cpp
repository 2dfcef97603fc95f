// Incremental Mindlin (4.8, 1.14, 1.15): dF = -K_t a ds with a the current contact radius and
// no unloading correction. Expected values are written out in the tests from the definition:
// the force along a path of varying load, the Coulomb truncation and the reversal, the energies
// (|F|^2 / (2 K_t a), dissipation and the energy the law creates when a sticking contact
// shrinks), and a whole oblique collision against the independent integrator of
// support/sphere_flat_mindlin.hpp.
#include "asperity/dem/contact/tangential/mindlin.hpp"

#include "support/mindlin_collision.hpp"
#include "support/prescribed_contact.hpp"
#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace asperity;
using namespace asperity::dem;
using asperity::testing::relative;

static_assert(TangentialLaw<Mindlin>);

namespace {

constexpr double k_t = 4.0e10;   // N/m^2 (8 G*, G* = 5 GPa)
constexpr double r_eff = 0.6e-3; // m
constexpr double dt = 1e-7;      // s

using Step = testing::PrescribedStep;

TangentialResult step(Mindlin::state& s, const Step& x, double friction_load, double mu = 10.0,
                      double damping = 0.0) {
    return testing::prescribed_step<Mindlin>(Mindlin::from_stiffness(k_t, mu), s, x, r_eff, dt,
                                             friction_load, damping);
}

} // namespace

TEST_CASE("Mindlin: each increment uses the current radius, the stored force is kept (4.8)") {
    // Loading, holding, unloading and reloading with a turning sliding velocity; mu = 10 keeps
    // it sticking. The expectation is the recurrence written out by hand: F_n = F_{n-1} - K_t
    // sqrt(R* alpha_n) v_n dt.
    std::vector<Step> path;
    for (int n = 0; n < 40; ++n) // loading at 0.02 m/s along x
        path.push_back({1e-6 * (1 + n), Vec3(0.02, 0.0, 0.0)});
    for (int n = 0; n < 20; ++n) // the load doubles at rest: no increment
        path.push_back({40e-6 + 2e-6 * n, Vec3::Zero()});
    for (int n = 0; n < 50; ++n) // unloading while sliding back along y and x
        path.push_back({80e-6 - 1.5e-6 * n, Vec3(-0.01, 0.015, 0.0)});
    Mindlin::state s;
    Vec3 expected = Vec3::Zero();
    for (const Step& x : path) {
        const double a = std::sqrt(r_eff * x.overlap);
        expected -= k_t * a * x.velocity * dt;
        const TangentialResult r = step(s, x, 1.0);
        REQUIRE_FALSE(r.sliding);
        REQUIRE(r.force.x() == relative(expected.x(), 1e-12));
        REQUIRE(std::abs(r.force.y() - expected.y()) <= 1e-12 * expected.norm());
        REQUIRE(r.force.z() == 0.0);
        REQUIRE(r.elastic_energy == relative(expected.squaredNorm() / (2.0 * k_t * a), 1e-12));
    }
    // At the end of loading the force is -K_t v dt sum_n sqrt(R* n 1e-6): 2.83e-2 N; doubling
    // the load at rest kept it (the total-displacement form would have multiplied it by sqrt 2).
    Mindlin::state t;
    TangentialResult r;
    for (int n = 0; n < 60; ++n)
        r = step(t, path[n], 1.0);
    double sum = 0.0;
    for (int n = 1; n <= 40; ++n)
        sum += std::sqrt(r_eff * 1e-6 * n);
    CHECK(r.force.x() == relative(-k_t * 0.02 * dt * sum, 1e-13));
}

TEST_CASE("Mindlin slides at mu F, truncates the stored force and unloads with slope K_t a") {
    const double mu = 0.3, load = 0.02; // limit 6e-3 N
    const double overlap = 4e-6, a = std::sqrt(r_eff * overlap);
    const double k = k_t * a; // 1.96e6 N/m: 3.9e-3 N per step of 2e-9 m
    Mindlin::state s;
    TangentialResult r;
    for (int n = 0; n < 10; ++n)
        r = step(s, {overlap, Vec3(0.0, 0.02, 0.0)}, load, mu);
    CHECK(r.sliding);
    CHECK(r.force.y() == relative(-mu * load, 1e-14));
    CHECK(to_vec3(s.force).y() == relative(-mu * load, 1e-14));
    // Steady sliding at the limit dissipates the sliding work mu F v dt: the bodies feel -mu F
    // before and after the step, and the stored energy does not change (the truncated trial
    // energy, (|F_trial|^2 - (mu F)^2) / (2k) with F_trial = -mu F - k v dt, is larger by
    // (k v dt)^2 / (2k), 0.5 % here).
    CHECK(r.dissipated == relative(mu * load * 0.02 * dt, 1e-12));
    CHECK(r.elastic_energy == relative(mu * mu * load * load / (2.0 * k), 1e-13));
    // Reversal: F = -mu F + k v dt n until +mu F.
    for (int n = 1; n <= 3; ++n) {
        r = step(s, {overlap, Vec3(0.0, -0.02, 0.0)}, load, mu);
        CHECK_FALSE(r.sliding);
        CHECK(r.force.y() == relative(-mu * load + n * k * 0.02 * dt, 1e-12));
        CHECK(r.dissipated == 0.0);
    }
    r = step(s, {overlap, Vec3(0.0, -0.02, 0.0)}, load, mu);
    CHECK(r.sliding);
    CHECK(r.force.y() == relative(mu * load, 1e-14));
    // No friction without a friction load.
    r = step(s, {overlap, Vec3(0.0, -0.02, 0.0)}, 0.0, mu);
    CHECK(r.force.norm() == 0.0);
}

TEST_CASE("Mindlin energy: stiffening loses, shrinking creates |F|^2 / 2 (1/k - 1/k_old)") {
    // Load along x at alpha = 10 um, then change the overlap at rest.
    Mindlin::state s;
    TangentialResult r;
    double work = 0.0;
    Vec3 previous = Vec3::Zero();
    for (int n = 0; n < 30; ++n) {
        r = step(s, {10e-6, Vec3(0.03, 0.0, 0.0)}, 1.0);
        // Trapezoid work of the force on the spring: exact for a linear spring.
        work -= 0.5 * (previous + r.force).dot(Vec3(0.03, 0.0, 0.0)) * dt;
        previous = r.force;
        REQUIRE(r.dissipated == 0.0);
    }
    CHECK(r.elastic_energy == relative(work, 1e-12));
    const double f2 = r.force.squaredNorm();
    const auto energy = [&](double overlap) {
        return f2 / (2.0 * k_t * std::sqrt(r_eff * overlap));
    };
    // A stiffer contact holds the same force with less energy: the difference is dissipated.
    r = step(s, {20e-6, Vec3::Zero()}, 1.0);
    CHECK(r.force.squaredNorm() == relative(f2, 1e-15));
    CHECK(r.elastic_energy == relative(energy(20e-6), 1e-13));
    CHECK(r.dissipated == relative(energy(10e-6) - energy(20e-6), 1e-12));
    // Back to 5 um: the same force on a softer spring holds more energy, created by the law (no
    // unloading correction); it is not dissipation, so nothing is reported.
    r = step(s, {5e-6, Vec3::Zero()}, 1.0);
    CHECK(r.force.squaredNorm() == relative(f2, 1e-15));
    CHECK(r.elastic_energy == relative(energy(5e-6), 1e-13));
    CHECK(r.elastic_energy > 1.4 * energy(10e-6));
    CHECK(r.dissipated == 0.0);
}

TEST_CASE("Mindlin damping adds -eta_t v while sticking, capped at the limit") {
    const double overlap = 4e-6, a = std::sqrt(r_eff * overlap), eta = 20.0;
    Mindlin::state s;
    const Vec3 v(0.02, 0.0, 0.0);
    TangentialResult r = step(s, {overlap, v}, 1.0, 10.0, eta);
    const double elastic = -k_t * a * 0.02 * dt;
    CHECK(r.force.x() == relative(elastic - eta * 0.02, 1e-13));
    CHECK(to_vec3(s.force).x() == relative(elastic, 1e-13)); // the dashpot is not stored
    CHECK(r.dissipated == relative(eta * 0.02 * 0.02 * dt, 1e-12));
    r = step(s, {overlap, v}, 0.01, 10.0, eta); // limit 0.1 N < |F|
    CHECK(r.force.norm() == relative(0.1, 1e-14));
    CHECK(r.sliding);
}

TEST_CASE("Mindlin carries its force into the turning tangent plane, magnitude kept") {
    // The normal turns by 0.3 rad about y in 30 steps at rest: a force along x turns with it,
    // to (cos phi, 0, -sin phi) |F|.
    const auto p = Mindlin::from_stiffness(k_t, 10.0);
    NormalResult normal;
    normal.contact_radius = std::sqrt(r_eff * 4e-6);
    ContactGeometry g;
    g.normal = Vec3::UnitZ();
    g.sliding_velocity = Vec3(0.02, 0.0, 0.0);
    g.dt = dt;
    Mindlin::state s;
    TangentialResult r = Mindlin::evaluate(p, g, normal, 1.0, 0.0, s);
    const double magnitude = r.force.norm();
    g.sliding_velocity = Vec3::Zero();
    for (int n = 1; n <= 30; ++n) {
        const double phi = 0.01 * n;
        g.normal = Vec3(std::sin(phi), 0.0, std::cos(phi));
        r = Mindlin::evaluate(p, g, normal, 1.0, 0.0, s);
        REQUIRE((r.force + magnitude * Vec3(std::cos(phi), 0.0, -std::sin(phi))).norm() <=
                1e-13 * magnitude);
        REQUIRE(std::abs(r.force.dot(g.normal)) <= 1e-15 * magnitude);
    }
}

TEST_CASE("Mindlin at zero contact radius keeps its force and stores no energy") {
    Mindlin::state s;
    step(s, {4e-6, Vec3(0.02, 0.0, 0.0)}, 1.0);
    const Vec3 stored = to_vec3(s.force);
    const TangentialResult r = step(s, {0.0, Vec3(0.02, 0.0, 0.0)}, 1.0);
    CHECK(r.force.x() == stored.x());
    CHECK(r.elastic_energy == 0.0);
}

TEST_CASE("Mindlin in an oblique collision matches an independent integration") {
    const testing::SphereOnFlat in = testing::steel_stick_slip(false);
    const auto lib = testing::library_sphere_on_flat<Mindlin>(in);
    testing::check_matches(lib, testing::sphere_on_flat(in), 1e-9);
    CHECK(lib.final_kinetic_energy < lib.initial_kinetic_energy);
}

TEST_CASE("Mindlin rejects invalid parameters, naming them") {
    CHECK_THROWS_WITH_AS(Mindlin::from_stiffness(-1.0, 0.3), doctest::Contains("'k_t'"),
                         InvalidParameter);
    CHECK_THROWS_WITH_AS(Mindlin::from_shear_modulus(0.0, 0.3),
                         doctest::Contains("'effective_shear_modulus'"), InvalidParameter);
    CHECK_THROWS_WITH_AS(Mindlin::from_stiffness(k_t, -0.5),
                         doctest::Contains("'friction_coefficient'"), InvalidParameter);
}
