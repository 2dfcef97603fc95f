// A pair's history seen from its other particle (swapped_state.hpp): the engine keeps a pair in
// the row of its smaller index, and a re-sort can exchange i and j. Evaluated from j's side with
// the swapped state, every law must give the same contact: force on j = -force on i and the
// torques exchanged, at every step of a history loaded from i's side.
#include "asperity/dem/contact/swapped_state.hpp"

#include "asperity/dem/contact/contact.hpp"
#include "asperity/dem/contact/damping/viscoelastic.hpp"
#include "asperity/dem/contact/material.hpp"
#include "asperity/dem/contact/normal/hertz.hpp"
#include "asperity/dem/contact/normal/jkr.hpp"
#include "asperity/dem/contact/rolling/epsd_rolling.hpp"
#include "asperity/dem/contact/rolling/rolling_and_twisting.hpp"
#include "asperity/dem/contact/rolling/twisting_spring.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"
#include "asperity/dem/contact/tangential/mindlin.hpp"
#include "asperity/dem/contact/tangential/thornton_yin.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <type_traits>

using namespace asperity;
using namespace asperity::dem;

namespace {
constexpr double dt = 1e-7;

BodyState sphere(const Vec3& position, const Vec3& velocity, const Vec3& spin, double radius) {
    return {position, velocity, spin, radius, 1e-5};
}

// Loads the history from i's side, and at every step hands the swapped state to j's side:
// returns the largest mismatch of the two evaluations, relative to the force and torque scales.
template <class Model>
double swap_mismatch(const typename Model::params& p, const BodyState& i, const BodyState& j,
                     int steps) {
    const ContactGeometry g_ij = sphere_sphere(i.position - j.position, i, j, dt);
    const ContactGeometry g_ji = sphere_sphere(j.position - i.position, j, i, dt);
    typename Model::state s{};
    double worst = 0.0;
    for (int n = 0; n < steps; ++n) {
        const auto a = Model::evaluate(p, g_ij, s);
        const auto b = Model::evaluate(p, g_ji, swapped(s));
        REQUIRE(a.active);
        const double f = a.force_i.norm(), t = a.torque_i.norm() + a.torque_j.norm();
        worst =
            std::max({worst, (a.force_i + b.force_i).norm() / f,
                      (a.torque_i - b.torque_j).norm() / t, (a.torque_j - b.torque_i).norm() / t});
        s = a.state;
    }
    return worst;
}

// i grazes j: overlap 4 um, sliding and spinning, so every spring loads in 3-D.
const BodyState i = sphere(Vec3(0.3e-3, 0.2e-3, 1.2e-3 - 4e-6), Vec3(0.05, -0.02, 0.01),
                           Vec3(3.0, 40.0, 25.0), 0.6e-3);
const BodyState j =
    sphere(Vec3(0.3e-3, 0.2e-3, 0.0), Vec3(-0.01, 0.03, 0.0), Vec3(-8.0, 2.0, -5.0), 0.6e-3);
} // namespace

TEST_CASE("history spring, rolling and twisting: the swapped state gives the same contact") {
    using Model = Contact<Hertz, Viscoelastic, HistorySpring, NoAdhesion,
                          RollingAndTwisting<EpsdRolling, TwistingSpring>>;
    Model::params p;
    p.normal = Hertz::from_stiffness(3.44e9);
    p.damping = Viscoelastic::from_coefficient(380.0);
    p.tangential = HistorySpring::from_stiffness(4.34e5, 0.5);
    p.rolling = {EpsdRolling::from_stiffness(0.1, 4.34e5),
                 TwistingSpring::from_stiffness(0.1, 4.34e5)};
    CHECK(swap_mismatch<Model>(p, i, j, 200) < 1e-12);
}

TEST_CASE("Mindlin and Thornton-Yin: the swapped state gives the same contact") {
    const Elastic steel = Elastic::with_shear_modulus(200e9, 0.3, 79.3e9);
    SUBCASE("Mindlin") {
        using Model = Contact<Hertz, NoDamping, Mindlin>;
        Model::params p;
        p.normal = Hertz::from_stiffness(3.44e9);
        p.tangential = Mindlin::from_shear_modulus(effective_shear_modulus(steel, steel), 0.3);
        CHECK(swap_mismatch<Model>(p, i, j, 200) < 1e-12);
    }
    SUBCASE("Thornton-Yin on JKR") {
        using Model = Contact<Jkr, NoDamping, ThorntonYin>;
        Model::params p;
        p.normal = Jkr::from_energy_release_rate(effective_youngs_modulus(steel, steel), 0.32);
        p.tangential = ThorntonYin::from_materials(steel, steel, 0.3);
        CHECK(swap_mismatch<Model>(p, i, j, 200) < 1e-12);
    }
}

// A state without history fields is its own swap; one with fields and no swapped() is refused.
namespace {
struct Empty {};
} // namespace
static_assert(SwappableState<Empty> && std::is_empty_v<decltype(swapped(Empty{}))>);
static_assert(!SwappableState<std::array<double, 3>>);

TEST_CASE("Thornton-Yin's swap negates the displacement, keeps the scalars, and undoes itself") {
    const ThorntonYin::state s{{1.0, -2.0, 3.0}, 4.5, true};
    const ThorntonYin::state t = swapped(s);
    CHECK(t.displacement == StoredVec3{-1.0, 2.0, -3.0});
    CHECK(t.previous_force == 4.5);
    CHECK(t.peeled);
    CHECK(swapped(t).displacement == s.displacement);
}
