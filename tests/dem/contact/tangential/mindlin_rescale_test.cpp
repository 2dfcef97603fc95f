// Incremental Mindlin with the unloading correction (LAMMPS mindlin_rescale/force): when the
// contact radius shrinks the stored force is first scaled by a / a_old. Expected values are
// written out from the definition: the force along a path of varying load, the exact a / a_0
// scaling of a held force, the energy account (|F|^2 / (2 K_t a), dissipation >= 0 closing the
// work to round-off), the swap of i and j, and an oblique collision against the independent
// integrator of support/sphere_flat_mindlin.hpp.
#include "asperity/dem/contact/tangential/mindlin_rescale.hpp"

#include "asperity/dem/contact/contact.hpp"
#include "asperity/dem/contact/normal/hertz.hpp"
#include "asperity/dem/contact/swapped_state.hpp"

#include "support/mindlin_collision.hpp"
#include "support/prescribed_contact.hpp"
#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace asperity;
using namespace asperity::dem;
using asperity::testing::relative;

static_assert(TangentialLaw<MindlinRescale>);

namespace {

constexpr double k_t = 4.0e10;   // N/m^2
constexpr double r_eff = 0.6e-3; // m
constexpr double dt = 1e-7;      // s

using Step = testing::PrescribedStep;

TangentialResult step(MindlinRescale::state& s, const Step& x, double friction_load,
                      double mu = 10.0) {
    return testing::prescribed_step<MindlinRescale>(MindlinRescale::from_stiffness(k_t, mu), s, x,
                                                    r_eff, dt, friction_load);
}

// Load, hold while the load grows, unload while sliding in another direction, and slide at the
// Coulomb limit (mu F = 0.01 N) on the way: every branch of the law.
std::vector<Step> test_path() {
    std::vector<Step> path;
    for (int n = 0; n < 40; ++n)
        path.push_back({1e-6 * (1 + n), Vec3(0.02, 0.0, 0.0)});
    for (int n = 0; n < 20; ++n)
        path.push_back({40e-6 + 2e-6 * n, Vec3::Zero()});
    for (int n = 0; n < 50; ++n)
        path.push_back({80e-6 - 1.5e-6 * n, Vec3(-0.01, 0.015, 0.0)});
    for (int n = 0; n < 30; ++n)
        path.push_back({5e-6 + 1e-7 * n, Vec3(0.0, 0.4, 0.0)});
    return path;
}

} // namespace

TEST_CASE("MindlinRescale: F <- F min(1, a / a_old) - K_t a v dt, truncated at mu F") {
    const double mu = 0.01; // the limit mu * 1 N = 0.01 N is reached while sliding along y
    MindlinRescale::state s;
    Vec3 expected = Vec3::Zero();
    double a_old = 0.0;
    int slid = 0;
    for (const Step& x : test_path()) {
        const double a = std::sqrt(r_eff * x.overlap);
        if (a < a_old)
            expected *= a / a_old;
        expected -= k_t * a * x.velocity * dt;
        if (expected.norm() > mu)
            expected *= mu / expected.norm();
        a_old = a;
        const TangentialResult r = step(s, x, 1.0, mu);
        slid += r.sliding ? 1 : 0;
        REQUIRE(std::abs(r.force.x() - expected.x()) <= 1e-12 * expected.norm());
        REQUIRE(std::abs(r.force.y() - expected.y()) <= 1e-12 * expected.norm());
        REQUIRE(r.elastic_energy == relative(expected.squaredNorm() / (2.0 * k_t * a), 1e-12));
    }
    CHECK(slid > 10);
}

TEST_CASE("MindlinRescale: a held force follows the radius down, F = F_0 a / a_0, not up") {
    MindlinRescale::state s;
    TangentialResult r;
    for (int n = 0; n < 20; ++n)
        r = step(s, {30e-6, Vec3(0.02, 0.01, 0.0)}, 1.0);
    const Vec3 f0 = r.force;
    const double a0 = std::sqrt(r_eff * 30e-6);
    for (int n = 1; n <= 25; ++n) { // unloading to 5 um at rest
        const double overlap = 30e-6 - 1e-6 * n;
        r = step(s, {overlap, Vec3::Zero()}, 1.0);
        REQUIRE((r.force - f0 * (std::sqrt(r_eff * overlap) / a0)).norm() <= 1e-14 * f0.norm());
    }
    const Vec3 f1 = r.force;
    for (int n = 1; n <= 10; ++n) // reloading at rest: kept
        r = step(s, {5e-6 + 2e-6 * n, Vec3::Zero()}, 1.0);
    CHECK((r.force - f1).norm() <= 1e-15 * f1.norm());
    CHECK(f1.norm() == relative(f0.norm() * std::sqrt(5.0 / 30.0), 1e-13));
}

TEST_CASE("MindlinRescale is passive: dissipation >= 0 closes the work on the contact") {
    // Work done on the contact in a step, from the recurrence written out here: the trapezoid
    // of the forces the bodies feel, the carried force F_c = F_old min(1, a / a_old) and the
    // new force F (the trial force F_c - K_t a v dt, limited), W = -(F_c + F) / 2 . v dt.
    // The law's dissipation
    // must equal W - (E - E_old), with E = |F|^2 / (2 K_t a), and never be negative.
    const double mu = 0.01;
    MindlinRescale::state s;
    Vec3 force = Vec3::Zero();
    double a_old = 0.0, energy_old = 0.0, work = 0.0, dissipated = 0.0;
    for (const Step& x : test_path()) {
        const double a = std::sqrt(r_eff * x.overlap);
        const Vec3 carried = a < a_old ? Vec3(force * (a / a_old)) : force;
        const Vec3 trial = carried - k_t * a * x.velocity * dt;
        force = trial.norm() > mu ? Vec3(trial * (mu / trial.norm())) : trial;
        const double energy = force.squaredNorm() / (2.0 * k_t * a);
        const double w = -0.5 * (carried + force).dot(x.velocity) * dt;
        const TangentialResult r = step(s, x, 1.0, mu);
        REQUIRE(r.dissipated >= 0.0);
        REQUIRE(std::abs(r.dissipated - (w - (energy - energy_old))) <=
                1e-12 * mu * mu / (k_t * a));
        work += w;
        dissipated += r.dissipated;
        energy_old = energy;
        a_old = a;
    }
    CHECK(dissipated > 0.1 * work);
    CHECK(work == relative(energy_old + dissipated, 1e-12));
}

TEST_CASE("MindlinRescale: the swapped state gives the same contact from j's side") {
    using Model = Contact<Hertz, NoDamping, MindlinRescale>;
    Model::params p;
    p.normal = Hertz::from_stiffness(3.44e9);
    p.tangential = MindlinRescale::from_shear_modulus(30e9, 0.3);
    Model::state s{};
    const double step_time = 1e-7;
    for (int n = 0; n < 60; ++n) {
        // Loading, then unloading (the rescale acts), sliding and spinning in 3-D.
        const double gap = 1.2e-3 - 1e-6 - 4e-6 * std::min(n, 59 - n) / 30.0;
        const BodyState i{Vec3(0.3e-3, 0.2e-3, gap), Vec3(0.05, -0.02, 0.01), Vec3(3, 40, 25),
                          0.6e-3, 1e-5};
        const BodyState j{Vec3(0.3e-3, 0.2e-3, 0.0), Vec3(-0.01, 0.03, 0.0), Vec3(-8, 2, -5),
                          0.6e-3, 1e-5};
        const auto a =
            Model::evaluate(p, sphere_sphere(i.position - j.position, i, j, step_time), s);
        const auto b =
            Model::evaluate(p, sphere_sphere(j.position - i.position, j, i, step_time), swapped(s));
        REQUIRE(a.active);
        REQUIRE((a.force_i + b.force_i).norm() <= 1e-12 * a.force_i.norm());
        REQUIRE((a.torque_i - b.torque_j).norm() <= 1e-12 * a.torque_i.norm());
        s = a.state;
    }
}

TEST_CASE("MindlinRescale in an oblique collision matches an independent integration") {
    const testing::SphereOnFlat in = testing::steel_stick_slip(true);
    const auto lib = testing::library_sphere_on_flat<MindlinRescale>(in);
    testing::check_matches(lib, testing::sphere_on_flat(in), 1e-9);
    CHECK(lib.final_kinetic_energy < lib.initial_kinetic_energy);
}
