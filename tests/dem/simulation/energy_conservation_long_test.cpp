// Elastic frictionless Hertz spheres in a fully periodic box (issue 3): total energy drift over
// 1e5 steps at dt = 0.05 of the collision time, and total momentum conserved to round-off, for
// both integrator policies.
//
// Collision time. t_c is the Hertz contact time (hertz_contact_time, material.hpp) of the
// typical collision of this gas: two spheres (R* = R/2, m* = m/2) meeting at the rms NORMAL
// impact speed, which the test measures (overlap rate at each contact's first evaluation):
// 1.06 .. 1.18 m/s over seeds, so t_c is taken at 1.1 m/s (t_c ~ v^-1/5: a 10 % error in v is a
// 2 % error in t_c). (The rms relative speed, 1.41 m/s, overweights grazing pairs, whose normal
// speed is what sets t_c.)
//
// Why the gas is large. The Hertz force is not smooth at alpha = 0 (F'' ~ alpha^-1/2), so every
// collision ends with an energy error that depends on the phase of its onset within a step:
// head-on at 0.05 t_c, e^2 - 1 over the onset phase has mean 2.5e-6 and standard deviation
// 5.7e-4 (8.9e-5 at 0.025 t_c; a 1-D quadrature of the scheme, both integrators alike). The
// errors of different collisions add up as a random walk with no drift, and the relative change
// of the total energy over 1e5 steps falls with N (more collisions, each a smaller share of the
// energy). Velocity Verlet, 0.05 t_c, rms over seeds of the drift defined below (largest in
// brackets): 2.3e-4 at N = 64 (12 seeds; 4.6e-4), 1.4e-4 at 512 (12; 2.8e-4), 3.8e-5 at 4 096
// (8; 5.2e-5), 4.3e-5 at 8 192 (6; 7.5e-5); position Verlet 4.9e-5 at 4 096 (8; 8.7e-5),
// 2.8e-5 at 8 192 (6; 5.3e-5). From 64 to 4 096 that is N^-0.43, near a pure walk's N^-1/2;
// beyond, six to eight seeds do not resolve the slope. With 8 192 spheres every seed tried
// meets the issue's 1e-4 with a margin of 1.3 or more (a round-off change of the kernel draws
// another realisation of the walk: ~2.5 sigma). With 64 spheres it is met at 0.025 t_c only
// (rms 3.6e-5 over four seeds and both integrators; largest 6.3e-5).
//
// Drift. The total energy during a collision carries the bounded error of the scheme (its
// shadow Hamiltonian; for position Verlet also the half-step elastic energy), and in a large gas
// some collision is always going on. The drift is therefore the mean relative energy over the
// last 1 % of the steps minus that over the first 1 % (each window ~50 collision times, which
// averages the bounded part out).
#include "asperity/dem/simulation/simulation.hpp"

#include "../support/engine_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <set>
#include <string>
#include <utility>

using namespace asperity;
using namespace asperity::dem;

namespace {
using Box = Periodic<Axis::x, Axis::y, Axis::z>;

// Sums the squared normal impact speeds of the contacts that began in this step.
struct ImpactSpeeds {
    std::set<std::pair<ParticleStore::Id, ParticleStore::Id>> touching, touching_now;
    double sum_squares = 0.0;
    std::size_t collisions = 0;
    void on_contact(const ContactRecord<test::ElasticModel::result>& c) {
        touching_now.insert({c.id_i, c.id_j});
        if (!touching.contains({c.id_i, c.id_j})) {
            sum_squares += c.geometry.overlap_rate * c.geometry.overlap_rate;
            ++collisions;
        }
    }
    void end_step() {
        touching.swap(touching_now);
        touching_now.clear();
    }
    [[nodiscard]] double rms() const { return std::sqrt(sum_squares / double(collisions)); }
};

struct GasRun {
    std::size_t spheres;
    double fraction_of_t_c;
    std::uint64_t seed;
    std::size_t observed_steps; // the first steps, in which the impacts are counted
};

// Runs 1e5 steps of the gas, checks momentum and the collision statistics, and returns the
// signed relative energy drift (top).
template <class Integrator>
double energy_drift(const char* name, const GasRun& run) {
    const double r = 0.6e-3, speed = 1.0;
    // Solid fraction 0.2 (6.6 mm for 64 spheres), velocity components uniform in [-1, 1] m/s.
    const double side = 6.6e-3 * std::cbrt(double(run.spheres) / 64.0);
    const Box box(Vec3::Zero(), Vec3::Constant(side));
    ParticleStore p =
        test::random_spheres(run.spheres, r, r, box.lo(), box.hi(), box, 0.0, speed, run.seed);
    const double k_n = 3.44e9, r_eff = 0.5 * r, m_eff = 0.5 * p.mass(0), v_typical = 1.1;
    const double t_c =
        hertz_contact_time(m_eff, r_eff, 3.0 * k_n / (4.0 * std::sqrt(r_eff)), v_typical);
    SimulationConfig c;
    c.time_step = run.fraction_of_t_c * t_c;
    c.time_step_check = TimeStepCheck::hertz_stiffness(p, k_n, v_typical);
    c.warnings = nullptr; // 0.05 t_c is 0.75 of the reference t_c / 15: a warning, expected
    Simulation<test::ElasticModel, VerletList, Integrator, Box> sim(
        std::move(p), TypePairTable<test::ElasticModel::params>::uniform(test::elastic_params()), c,
        box, VerletList(0.1 * r));
    const auto momentum = [&] {
        Vec3 total = Vec3::Zero();
        for (ParticleStore::Index i = 0; i < sim.particles().owned_count(); ++i)
            total += sim.particles().mass(i) * sim.particles().velocity(i);
        return total;
    };
    const auto energy = [&] { return sim.kinetic_energy() + sim.step_energy().elastic; };
    const Vec3 p0 = momentum();
    REQUIRE(sim.pair_history().active_count() == 0);
    const double e0 = energy();
    double scale = 0.0; // sum m |v|: round-off scale of the momentum
    for (ParticleStore::Index i = 0; i < sim.particles().owned_count(); ++i)
        scale += sim.particles().mass(i) * sim.particles().velocity(i).norm();
    double worst_momentum = 0.0, in_contact = 0.0, first = 0.0, last = 0.0;
    ImpactSpeeds impacts;
    const int steps = 100000, window = steps / 100;
    for (int s = 1; s <= steps; ++s) {
        if (std::size_t(s) <= run.observed_steps) {
            sim.step(impacts);
            impacts.end_step();
        } else {
            sim.step();
        }
        const double e = (energy() - e0) / e0;
        in_contact = std::max(in_contact, std::abs(e));
        if (s <= window)
            first += e / window;
        if (s > steps - window)
            last += e / window;
        if (s % 1000 == 0)
            worst_momentum = std::max(worst_momentum, (momentum() - p0).norm() / scale);
    }
    const double drift = last - first;
    MESSAGE(std::string(name) << ", " << run.spheres << " spheres, seed " << run.seed
                              << ", dt = " << run.fraction_of_t_c << " t_c: relative energy drift "
                              << drift << "; largest |E - E0| / E0 " << in_contact << "; momentum "
                              << worst_momentum << "; " << impacts.collisions
                              << " collisions in the first " << run.observed_steps
                              << " steps, rms normal impact speed " << impacts.rms() << " m/s");
    CHECK(worst_momentum < 1e-13);   // round-off: pair forces are equal and opposite
    CHECK(impacts.collisions > 400); // many collisions were integrated
    // t_c is that of the typical collision (see the top).
    CHECK(std::abs(impacts.rms() - v_typical) < 0.1 * v_typical);
    return drift;
}

template <class Integrator>
void check_issue_bound(const char* name) {
    // The issue's bound at the issue's step, in a gas large enough for the random walk (top).
    CHECK(std::abs(energy_drift<Integrator>(name, {8192, 0.05, 42, 2500})) < 1e-4);
    // With 64 spheres the walk's steps are 64x larger shares of the energy: at 0.05 t_c one
    // run drifts ~2e-4, at 0.025 t_c (each collision's error 6.4x smaller) it stays below 1e-4.
    CHECK(std::abs(energy_drift<Integrator>(name, {64, 0.025, 42, 100000})) < 1e-4);
}
} // namespace

TEST_CASE("energy and momentum of elastic spheres: velocity Verlet") {
    check_issue_bound<VelocityVerlet<OrientationUpdate::none>>("VelocityVerlet");
}

TEST_CASE("energy and momentum of elastic spheres: position Verlet") {
    check_issue_bound<PositionVerlet<OrientationUpdate::none>>("PositionVerlet");
}
