// settle: a small bed of soft spheres dropped on a flat wall comes to rest with kinetic energy
// below 1e-6 of its potential energy, both recomputed here from the particles (independently of
// the library's sums); a run that is stopped early reports that it did not settle, and the
// potential energy under a tilted gravity follows sum m |g| (x . up - floor).
#include "asperity/dem/contact.hpp"
#include "asperity/dem/contact/damping/viscoelastic.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"
#include "asperity/dem/engine.hpp"
#include "asperity/dem/insert/lattice.hpp"
#include "asperity/dem/scenario/settle.hpp"
#include "asperity/dem/wall/plane_wall.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace asperity;
using namespace asperity::dem;

namespace {

using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
using Bed = Simulation<Model, VerletList, VelocityVerlet<>, Periodic<Axis::x, Axis::y>, PlaneWall>;

constexpr double d = 1.2e-3, rho = 7900.0, g = 9.81;
constexpr double k_n = 3.44e6, k_d = 12.0, k_t = 434.0; // Table 3.1 softened 1000 x

Bed make_bed(std::size_t n) {
    const double side = 6 * d;
    const auto sites = insert::cubic_lattice(
        insert::BoxRegion(Vec3(0, 0, 0.05 * d), Vec3(side, side, 20 * d)), 1.15 * d, d / 2, n);
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> jitter(-0.05 * d, 0.05 * d);
    ParticleStore store;
    for (const auto& s : sites) {
        ParticleSpec spec;
        spec.radius = s.radius;
        spec.density = rho;
        spec.position = s.position + Vec3(jitter(random), jitter(random), 0.0);
        store.add(spec);
    }
    TypePairTable<Model::params> table(2);
    for (int j = 0; j < 2; ++j) {
        Model::params p;
        p.normal = Hertz::from_stiffness(k_n * (j == 1 ? std::sqrt(2.0) : 1.0));
        p.damping = Viscoelastic::from_coefficient(k_d * (j == 1 ? 2 * std::sqrt(2.0) : 1.0));
        p.tangential = HistorySpring::from_stiffness(k_t, 0.5);
        table.set(0, j, p);
    }
    table.set(1, 1, table.at(0, 0));
    SimulationConfig c;
    c.time_step = 3e-6;
    c.gravity = Vec3(0, 0, -g);
    c.time_step_check = TimeStepCheck::hertz_stiffness(store, k_n * std::sqrt(2.0), 0.5);
    c.time_step_check.warn_fraction = 1.0;
    return Bed(std::move(store), table, c,
               Periodic<Axis::x, Axis::y>(Vec3::Zero(), Vec3(side, side, 30 * d)),
               VerletList(0.1 * d), PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 1));
}

// The ratio recomputed from the particles: (1/2 m v^2 + 1/5 m R^2 w^2) / (m g z).
double independent_ratio(const ParticleStore& p) {
    double kinetic = 0, potential = 0;
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i) {
        const double r = p.radius(i);
        const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
        kinetic += 0.5 * m * p.velocity(i).squaredNorm() +
                   0.5 * 0.4 * m * r * r * p.angular_velocity(i).squaredNorm();
        potential += m * g * p.position(i).z();
    }
    return kinetic / potential;
}

} // namespace

TEST_CASE("a small bed settles below 1e-6 of its potential energy") {
    Bed bed = make_bed(120);
    scenario::SettleCriterion c;
    c.check_every = 500;
    c.max_steps = 200000;
    std::size_t checks = 0;
    const auto r =
        scenario::settle(bed, Vec3(0, 0, -g), 0.0, c, [&](std::size_t, double) { ++checks; });
    CHECK(r.settled);
    CHECK(r.ratio < 1e-6);
    CHECK(r.steps % c.check_every == 0);
    CHECK(checks == r.steps / c.check_every);
    const double ratio = independent_ratio(bed.particles());
    CHECK(ratio < 1e-6);
    CHECK(ratio == doctest::Approx(r.ratio).epsilon(1e-9));
    // at rest on the wall: every centre below the 20 d drop height, none below the wall
    for (ParticleStore::Index i = 0; i < bed.particles().owned_count(); ++i)
        CHECK(bed.particles().position(i).z() > 0.45 * d);
}

TEST_CASE("a run stopped early is not settled and reports the ratio it reached") {
    Bed bed = make_bed(120);
    scenario::SettleCriterion c;
    c.check_every = 100;
    c.max_steps = 300; // the spheres are still falling

    const auto r = scenario::settle(bed, Vec3(0, 0, -g), 0.0, c);
    CHECK_FALSE(r.settled);
    CHECK(r.steps == 300);
    CHECK(r.quenches == 2); // none after the last check
    const double ratio = independent_ratio(bed.particles());
    CHECK(ratio > 1e-6);
    CHECK(ratio == doctest::Approx(r.ratio).epsilon(1e-9));
}

TEST_CASE("potential energy is measured along -gravity from the floor") {
    ParticleStore p;
    ParticleSpec spec;
    spec.radius = 1e-3;
    spec.density = 1000.0;
    spec.position = Vec3(0.3, 0.1, 0.2);
    p.add(spec);
    spec.position = Vec3(-0.1, 0.5, 0.7);
    p.add(spec);
    const double m = 1000.0 * 4.0 / 3.0 * std::numbers::pi * 1e-9;
    const Vec3 gravity(3.0, -4.0, 0.0); // |g| = 5, up = (-0.6, 0.8, 0)
    const double h1 = -0.6 * 0.3 + 0.8 * 0.1, h2 = -0.6 * -0.1 + 0.8 * 0.5;
    CHECK(scenario::potential_energy(p, gravity, -1.0) ==
          doctest::Approx(m * 5.0 * (h1 + 1.0 + h2 + 1.0)).epsilon(1e-12));
}

TEST_CASE("bad settings are refused") {
    Bed bed = make_bed(10);
    scenario::SettleCriterion c;
    c.ratio = 0.0;
    CHECK_THROWS_AS(scenario::settle(bed, Vec3(0, 0, -g), 0.0, c), InvalidParameter);
    c = {};
    c.max_steps = 10;
    CHECK_THROWS_AS(scenario::settle(bed, Vec3(0, 0, -g), 0.0, c), InvalidParameter);
    c = {};
    CHECK_THROWS_AS(scenario::settle(bed, Vec3::Zero(), 0.0, c), InvalidParameter);
    CHECK_THROWS_AS(scenario::settle(bed, Vec3(0, 0, -g), 1.0, c), InvalidParameter); // floor above
}
