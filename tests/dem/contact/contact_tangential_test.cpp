// Tangential and rolling laws inside Contact<...>: a tangential force F_t on i at the contact
// point gives the torques -arm_i n x F_t on i and -arm_j n x F_t on j, a rolling torque M adds
// +M on i and -M on j, and the pair's angular momentum is conserved.
#include "asperity/dem/contact/contact.hpp"
#include "asperity/dem/contact/normal/hertz.hpp"
#include "asperity/dem/contact/normal/jkr.hpp"
#include "asperity/dem/contact/rolling/epsd_rolling.hpp"
#include "asperity/dem/contact/rolling/rolling_and_twisting.hpp"
#include "asperity/dem/contact/rolling/twisting_spring.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"
#include "asperity/dem/contact/tangential/thornton_yin.hpp"

#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

using namespace asperity;
using namespace asperity::dem;
using asperity::testing::relative;

namespace {

constexpr double k_t = 3.0e5; // N/m
constexpr double dt = 1e-6;

BodyState sphere(const Vec3& position, const Vec3& velocity, const Vec3& spin, double radius) {
    return {position, velocity, spin, radius, 1e-5};
}

/// Angular momentum balance about the origin: x_i x F_i + x_j x (-F_i) + tau_i + tau_j = 0.
template <class Result>
double angular_momentum_residual(const Result& r, const Vec3& x_i, const Vec3& x_j) {
    return ((x_i - x_j).cross(r.force_i) + r.torque_i + r.torque_j).norm();
}

} // namespace

TEST_CASE("torques of the tangential force at the contact point of unequal spheres") {
    using Model = Contact<Hertz, NoDamping, HistorySpring>;
    Model::params p;
    p.normal = Hertz::from_stiffness(3.44e9);
    p.tangential = HistorySpring::from_stiffness(k_t, 0.5);
    const Vec3 n = Vec3(0.0, 0.6, 0.8);
    const Vec3 x_j = Vec3(0.1, 0.2, 0.3);
    const Vec3 x_i = x_j + (1e-3 + 2e-3 - 1e-5) * n; // overlap 10 um
    const BodyState i = sphere(x_i, Vec3(0.02, 0.0, 0.0), Vec3(0.0, 0.0, 4.0), 1e-3);
    const BodyState j = sphere(x_j, Vec3::Zero(), Vec3(1.0, 0.0, 0.0), 2e-3);
    const ContactGeometry g = sphere_sphere(x_i - x_j, i, j, dt);
    const Model::result r = Model::evaluate(p, g, Model::state{});
    REQUIRE(r.active);
    REQUIRE(g.overlap == relative(1e-5, 1e-9)); // 3 mm - 10 um in coordinates of ~0.3 m
    // One step of the spring: F_t = -K_t v_s dt, well below mu F_n.
    const Vec3 f_t = -k_t * g.sliding_velocity * dt;
    CHECK((r.tangential_force - f_t).norm() < 1e-14 * f_t.norm());
    CHECK(std::abs(f_t.dot(g.normal)) < 1e-15 * f_t.norm());
    // The contact point, in the overlap's mid-plane: arm_i = R_i - alpha/2 from i's centre.
    const Vec3 contact_point = x_i - (1e-3 - 0.5e-5) * n;
    const Vec3 tau_i = (contact_point - x_i).cross(r.tangential_force);
    const Vec3 tau_j = (contact_point - x_j).cross(-r.tangential_force);
    CHECK((r.torque_i - tau_i).norm() < 1e-12 * tau_i.norm());
    CHECK((r.torque_j - tau_j).norm() < 1e-12 * tau_j.norm());
    CHECK((r.torque_i + g.arm_i * g.normal.cross(r.tangential_force)).norm() <
          1e-15 * tau_i.norm());
    CHECK((r.torque_j + g.arm_j * g.normal.cross(r.tangential_force)).norm() <
          1e-15 * tau_j.norm());
    // The balance cancels |x_i - x_j| |F| ~ 0.3 N m (normal force x branch) down to the
    // rounding of the unit normal: a few ulp of that, far below any real torque error (~tau).
    CHECK(angular_momentum_residual(r, x_i, x_j) < 1e-15 * (x_i - x_j).norm() * r.force_i.norm());
    // Normal 2/5 K_n alpha^{5/2} (1.9) plus tangential 1/2 |F_t|^2 / K_t, each independent.
    CHECK(r.elastic_energy ==
          relative(0.4 * 3.44e9 * std::pow(g.overlap, 2.5) + 0.5 * f_t.squaredNorm() / k_t, 1e-12));
}

TEST_CASE("friction on a spinning sphere against a wall opposes the spin") {
    using Model = Contact<Hertz, NoDamping, HistorySpring>;
    Model::params p;
    p.normal = Hertz::from_stiffness(3.44e9);
    p.tangential = HistorySpring::from_stiffness(k_t, 0.5);
    const BodyState i =
        sphere(Vec3(0.0, 0.0, 1e-3 - 2e-6), Vec3::Zero(), Vec3(0.0, 5.0, 0.0), 1e-3);
    const ContactGeometry g = sphere_wall(i, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), dt);
    // v_s = -arm_i omega x n = -5 arm_i x: the surface of i slides backwards over the wall.
    CHECK(g.sliding_velocity.x() == relative(-5.0 * (1e-3 - 2e-6), 1e-12));
    const Model::result r = Model::evaluate(p, g, Model::state{});
    CHECK(r.tangential_force.x() > 0.0);
    CHECK(r.torque_i.dot(i.angular_velocity) < 0.0);
    CHECK(r.torque_i.y() == relative(-(1e-3 - 2e-6) * r.tangential_force.x(), 1e-14));
    CHECK(r.torque_j.norm() == 0.0); // arm_j = 0 for a wall
}

TEST_CASE("rolling and twisting torques enter as +M on i and -M on j; history is committed") {
    using Resistance = RollingAndTwisting<EpsdRolling, TwistingSpring>;
    using Model = Contact<Hertz, NoDamping, HistorySpring, NoAdhesion, Resistance>;
    Model::params p;
    p.normal = Hertz::from_stiffness(3.44e9);
    p.tangential = HistorySpring::from_stiffness(k_t, 0.5);
    p.rolling = {EpsdRolling::from_stiffness(0.1, k_t), TwistingSpring::from_stiffness(0.1, k_t)};
    const Vec3 x_j = Vec3::Zero();
    const Vec3 x_i = Vec3(0.0, 0.0, 2.5e-3 - 4e-6);
    const BodyState i = sphere(x_i, Vec3(0.01, 0.0, 0.0), Vec3(0.0, 30.0, 20.0), 1e-3);
    const BodyState j = sphere(x_j, Vec3::Zero(), Vec3(0.0, -10.0, 0.0), 1.5e-3);
    const ContactGeometry g = sphere_sphere(x_i - x_j, i, j, dt);
    Model::state s{};
    Model::result r;
    for (int n = 0; n < 5; ++n) {
        r = Model::evaluate(p, g, s);
        s = r.state; // commit
    }
    // Rolling: omega_r = (0, 40, 0) for 5 steps; twisting: 20 rad/s about n = z.
    const double r_eff = effective_radius(1e-3, 1.5e-3);
    const Vec3 rolling = -k_t * r_eff * r_eff * Vec3(0.0, 40.0, 0.0) * 5 * dt;
    const double a = r.normal.contact_radius;
    const Vec3 twisting = -0.5 * k_t * a * a * 20.0 * 5 * dt * Vec3::UnitZ();
    const Vec3 lever = g.normal.cross(r.tangential_force);
    CHECK((r.torque_i - (-g.arm_i * lever + rolling + twisting)).norm() <
          1e-12 * r.torque_i.norm());
    CHECK((r.torque_j - (-g.arm_j * lever - rolling - twisting)).norm() <
          1e-12 * r.torque_j.norm());
    CHECK(angular_momentum_residual(r, x_i, x_j) < 1e-12 * r.torque_i.norm());
    CHECK(s.rolling.twisting.angle == relative(20.0 * 5 * dt, 1e-12));
    CHECK(to_vec3(s.rolling.rolling.angle)[1] == relative(40.0 * 5 * dt, 1e-12));
}

TEST_CASE("Thornton-Yin inside Contact<Jkr, ...> starts at 8 G* a with the JKR contact radius") {
    using Model = Contact<Jkr, NoDamping, ThorntonYin>;
    const Elastic glass = Elastic::with_shear_modulus(68.95e9, 0.33, 25.92e9); // Table 4.1
    Model::params p;
    p.normal = Jkr::from_energy_release_rate(effective_youngs_modulus(glass, glass), 0.32);
    p.tangential = ThorntonYin::from_materials(glass, glass, 0.3);
    const Vec3 x_i = Vec3(0.0, 0.0, 80e-6 - 2e-9);
    const BodyState i = sphere(x_i, Vec3(1e-4, 0.0, 0.0), Vec3::Zero(), 40e-6);
    const BodyState j = sphere(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), 40e-6);
    const ContactGeometry g = sphere_sphere(x_i, i, j, 1e-9);
    const Model::result r = Model::evaluate(p, g, Model::state{});
    REQUIRE(r.normal.in_contact);
    // JKR: P_c = 3/2 pi Gamma R* with R* = 20 um.
    CHECK(r.normal.pull_off_force == relative(1.5 * std::numbers::pi * 0.32 * 20e-6, 1e-12));
    // T is ~2e-5 T_c, and peeling shrinks a by a term quadratic in T / T_c: a(T) = a_JKR to 1e-10.
    const double g_star = effective_shear_modulus(glass, glass);
    CHECK(r.tangential_force.x() ==
          relative(-8 * g_star * r.normal.contact_radius * 1e-4 * 1e-9, 1e-9));
    CHECK_FALSE(r.state.tangential.peeled);
}
