// The constant force of k particle weights acting in contact (chapter 3 §V, Figs 3.3 right and
// 3.5 right), against hand values for 1.2 mm steel spheres (Table 3.1's model).
#include "asperity/core/type_pair_table.hpp"
#include "asperity/dem/contact/adhesion/constant_force.hpp"
#include "asperity/dem/contact/contact.hpp"
#include "asperity/dem/contact/law_name.hpp"
#include "asperity/dem/contact/normal/hertz.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"
#include "asperity/dem/engine.hpp"
#include "asperity/dem/observe/energy_budget.hpp"
#include "asperity/dem/wall/plane_wall.hpp"

#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>

using namespace asperity;
using namespace asperity::dem;
using asperity::testing::relative;

static_assert(AdhesionLaw<ConstantForce>);
static_assert(LaneAdhesionLaw<ConstantForce>);
static_assert(ConstantForce::acts_in_contact);
static_assert(law_name_v<ConstantForce> == "constant-force");
static_assert(Contact<Hertz, NoDamping, HistorySpring, ConstantForce>::lane_parallel);

namespace {

// m g of a 1.2 mm steel sphere (rho 7900 kg/m^3, g 9.81 m/s^2), by hand:
// pi/6 (1.2e-3)^3 = 9.0478e-10 m^3, x 7900 = 7.14775e-6 kg, x 9.81 = 7.011944e-5 N.
constexpr double steel_weight = 7.011944e-5;

ContactGeometry at_overlap(double overlap) {
    ContactGeometry g;
    g.overlap = overlap;
    g.effective_radius = 0.3e-3;
    return g;
}

NormalResult touching(bool in_contact) {
    NormalResult n;
    n.in_contact = in_contact;
    return n;
}

AdhesionResult evaluate(const ConstantForce::params& p, double overlap) {
    ConstantForce::state s;
    return ConstantForce::evaluate(p, at_overlap(overlap), touching(overlap > 0.0), s);
}

} // namespace

TEST_CASE("the weight of one particle is rho g pi d^3 / 6") {
    CHECK(ConstantForce::particle_weight(1.2e-3, 7900.0, 9.81) == relative(steel_weight, 1e-6));
    // d^3 scaling: a 5 % larger particle weighs 1.157625 times as much.
    CHECK(ConstantForce::particle_weight(1.26e-3, 7900.0, 9.81) ==
          relative(1.157625 * steel_weight, 1e-6));
}

TEST_CASE("five weights of cohesion attract with 5 W in contact and not across a gap") {
    const auto p = ConstantForce::from_weights(5.0, steel_weight);
    CHECK(p.cohesive_force == relative(3.505972e-4, 1e-6));
    const double alpha = 2e-6;
    const AdhesionResult in = evaluate(p, alpha);
    CHECK(in.force == relative(-3.505972e-4, 1e-6));
    // U = -k W alpha: -3.505972e-4 N x 2e-6 m.
    CHECK(in.potential_energy == relative(-7.011944e-10, 1e-6));
    const AdhesionResult apart = evaluate(p, -1e-9);
    CHECK(apart.force == 0.0);
    CHECK(apart.potential_energy == 0.0);
    CHECK(ConstantForce::interaction_range(p, 0.3e-3) == 0.0);
}

TEST_CASE("negative weights repel with |k| W in contact") {
    const auto p = ConstantForce::from_weights(-20.0, steel_weight);
    const AdhesionResult r = evaluate(p, 1e-6);
    CHECK(r.force == relative(20.0 * steel_weight, 1e-12));
    CHECK(r.potential_energy == relative(20.0 * steel_weight * 1e-6, 1e-12));
    CHECK(ConstantForce::from_weights(0.0, steel_weight).cohesive_force == 0.0);
}

TEST_CASE("the force is dU/d alpha and U is continuous at touching") {
    const auto p = ConstantForce::from_weights(3.0, steel_weight);
    const double h = 1e-9;
    for (const double alpha : {1e-8, 1e-6, 5e-6}) {
        const double numerical =
            (evaluate(p, alpha + h).potential_energy - evaluate(p, alpha - h).potential_energy) /
            (2 * h);
        CHECK(numerical == relative(evaluate(p, alpha).force, 1e-9));
    }
    CHECK(std::abs(evaluate(p, 1e-15).potential_energy) < 1e-18);
}

TEST_CASE("composed with Hertz: the contact rests where K alpha^1.5 = k W; friction load is "
          "the repulsive Hertz force") {
    using Model = Contact<Hertz, NoDamping, HistorySpring, ConstantForce>;
    Model::params p;
    p.normal = Hertz::from_stiffness(3.44e9);
    p.tangential = HistorySpring::from_stiffness(4.34e5, 0.5);
    p.adhesion = ConstantForce::from_weights(5.0, steel_weight);
    // (5 W / K)^(2/3) = (3.505972e-4 / 3.44e9)^(2/3) = 2.181892e-9 m, by hand.
    const double rest = 2.181892e-9;
    const auto at = [&](double alpha) {
        ContactGeometry g = at_overlap(alpha);
        g.normal = Vec3::UnitX();
        return Model::evaluate(p, g, Model::state{});
    };
    const auto r = at(rest);
    CHECK(std::abs(r.normal_force) < 1e-5 * p.adhesion.cohesive_force);
    CHECK(at(1.01 * rest).normal_force > 0.0);
    CHECK(at(0.99 * rest).normal_force < 0.0);
    // The Coulomb limit uses the Hertz force K alpha^1.5 (= 5 W at rest), not F_n = 0.
    CHECK(Model::friction_load(p, r.normal, DampingResult{}) == relative(5.0 * steel_weight, 1e-5));
    // Energy of the contact: Hertz 2/5 K alpha^2.5 plus U = -5 W alpha.
    CHECK(r.adhesion_energy == relative(-5.0 * steel_weight * rest, 1e-12));
}

TEST_CASE("a cohesive bounce in the engine: U carries the work, the energy budget closes") {
    // A 0.5 mm sphere (2500 kg/m^3) at 0.3 m/s onto a floor 10 um below, g = 9.81, Hertz
    // E* = 1e8 Pa, no damping, 5 of its weights of cohesion in contact: it leaves again (the
    // cohesion's work in and out cancels) and the total is E_0 = m v0^2 / 2 + m g z0. Without U
    // the work -5 W alpha (alpha_max ~ 6 um) would show as hysteresis of ~2e-3 E_0.
    using Model = Contact<Hertz, NoDamping, Frictionless, ConstantForce>;
    const double radius = 0.5e-3, density = 2500, g = 9.81, v0 = 0.3, z0 = 0.51e-3, dt = 2e-8;
    const double m = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
    Model::params p;
    p.normal = Hertz::from_modulus(1e8);
    p.adhesion = ConstantForce::from_weights(5.0, m * g);
    TypePairTable<Model::params> table(2);
    table.set(0, 0, p);
    table.set(0, 1, p);
    table.set(1, 1, p);
    ParticleStore store;
    store.add({.radius = radius,
               .density = density,
               .position = Vec3(0, 0, z0),
               .velocity = Vec3(0, 0, -v0)});
    SimulationConfig c;
    c.time_step = dt;
    c.gravity = Vec3(0, 0, -g);
    c.time_step_check.override_check = true; // t_c ~ 45 us = 2000 dt
    Simulation<Model, AllPairs, VelocityVerlet<>, Open, PlaneWall> sim(
        std::move(store), table, c, Open{}, AllPairs{}, PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 1));
    const double energy0 = 0.5 * m * v0 * v0 + m * g * z0;
    observe::EnergyBudget budget;
    double deepest = 0.0, hysteresis = 0.0;
    for (int s = 0; s < 6000; ++s) {
        budget.step(sim);
        deepest = std::min(deepest, budget.totals().adhesion_potential);
        hysteresis = std::max(hysteresis, std::abs(budget.totals().adhesion_hysteresis));
    }
    REQUIRE(sim.particles().velocity(0).z() > 0.0); // bounced, in flight again
    CHECK(budget.totals().adhesion_potential == 0.0);
    CHECK(deepest < -1e-3 * energy0); // U was there in contact
    CHECK(std::abs(budget.totals().total() - energy0) < 1e-9 * energy0);
    CHECK(hysteresis < 2e-5 * energy0);
    MESSAGE("cohesive bounce: (total - E_0) / E_0 = "
            << (budget.totals().total() - energy0) / energy0 << ", min U / E_0 = "
            << deepest / energy0 << ", max |H| / E_0 = " << hysteresis / energy0);
}

TEST_CASE("a lane group gives each contact the scalar result") {
    const auto p = ConstantForce::from_weights(-7.5, steel_weight);
    ContactGeometryT<lanes::Real> g;
    g.overlap = lanes::Real([](auto l) { return (static_cast<double>(l) - 0.5) * 1e-6; });
    NormalResultT<lanes::Real> n;
    n.in_contact = g.overlap > 0.0;
    ConstantForce::state s;
    const auto r = ConstantForce::evaluate(p, g, n, s);
    for (std::size_t l = 0; l < lanes::width; ++l) {
        const AdhesionResult one = evaluate(p, (static_cast<double>(l) - 0.5) * 1e-6);
        CHECK(r.force[l] == one.force);
        CHECK(r.potential_energy[l] == one.potential_energy);
    }
}

TEST_CASE("per type pair: +-5 weights A-A / B-B and -20 ... +20 weights A-B") {
    TypePairTable<ConstantForce::params> table(2);
    table.set(0, 0, ConstantForce::from_weights(5.0, steel_weight));
    table.set(1, 1, ConstantForce::from_weights(-5.0, steel_weight));
    table.set(0, 1, ConstantForce::from_weights(-20.0, steel_weight));
    CHECK(evaluate(table(0, 0), 1e-6).force == relative(-5.0 * steel_weight, 1e-12));
    CHECK(evaluate(table(1, 1), 1e-6).force == relative(5.0 * steel_weight, 1e-12));
    CHECK(evaluate(table(1, 0), 1e-6).force == relative(20.0 * steel_weight, 1e-12));
    CHECK(table.complete());
}

TEST_CASE("the factory refuses a non-finite k and a weight that is not positive") {
    const double inf = std::numeric_limits<double>::infinity();
    CHECK_THROWS_AS(ConstantForce::from_weights(inf, steel_weight), InvalidParameter);
    CHECK_THROWS_AS(ConstantForce::from_weights(std::nan(""), steel_weight), InvalidParameter);
    CHECK_THROWS_AS(ConstantForce::from_weights(5.0, 0.0), InvalidParameter);
    CHECK_THROWS_AS(ConstantForce::from_weights(5.0, -1.0), InvalidParameter);
    CHECK_THROWS_WITH_AS(ConstantForce::from_weights(5.0, inf),
                         doctest::Contains("particle_weight"), InvalidParameter);
    CHECK_THROWS_AS(static_cast<void>(ConstantForce::particle_weight(0.0, 7900.0, 9.81)),
                    InvalidParameter);
    CHECK_THROWS_AS(static_cast<void>(ConstantForce::particle_weight(1.2e-3, -1.0, 9.81)),
                    InvalidParameter);
    CHECK_THROWS_AS(static_cast<void>(ConstantForce::particle_weight(1.2e-3, 7900.0, 0.0)),
                    InvalidParameter);
}
