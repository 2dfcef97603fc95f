#pragma once
// The contact model and the options of examples/shear_plates: the seed's (3.1) force law
// (Hertz K_n alpha^{3/2} + viscoelastic K_d sqrt(alpha) alpha_dot, history spring k_t with
// Coulomb limit mu), its parameters for each type pair, the presets and the validation of
// every option before anything runs. Not part of the library.
#include <asperity/core/error.hpp>
#include <asperity/dem/contact.hpp>
#include <asperity/dem/contact/damping/viscoelastic.hpp>
#include <asperity/dem/contact/material.hpp>
#include <asperity/dem/contact/tangential/history_spring.hpp>
#include <asperity/dem/scenario/binary_collision.hpp>
#include <asperity/dem/scenario/shear_plates.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

namespace asperity::examples::shear {

using namespace asperity::dem;
using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
using Cell = scenario::ShearPlatesSimulation<Model>;

/// Every option of a run (SI units). Defaults: the seed preset.
struct Options {
    std::string preset = "seed";
    scenario::ShearPlatesGeometry geometry;
    double kn = 3.44e9; ///< Hertz K_n [N m^-3/2] of two mean free particles (Table 3.1)
    double kd = 380.0;  ///< viscoelastic K_d [N s m^-3/2] of two mean free particles
    /// Instead of kd (when > 0): the normal restitution of two mean free particles colliding
    /// head-on at the plates' relative speed, in (0, 1); kd_for_restitution gives K_d.
    double restitution = 0.0;
    double kt = 4.34e5;             ///< history-spring k_t [N/m] (Table 3.1)
    double mu = 0.5;                ///< free-free friction coefficient
    double mu_wall = 0.5;           ///< wall-free friction coefficient (the seed: 0.5 throughout)
    double dt = 2e-7;               ///< [s]
    double top_speed = 0.12;        ///< [m/s] along +x (the seed: 12 cm/s)
    double bottom_speed = 0.0;      ///< [m/s] along +x
    double normal_load = 0.0;       ///< [N] on the top plate besides its weight
    double discard = 0.5;           ///< shearing time before the steady window [s]
    double sample = 2.0;            ///< steady window [s]
    std::size_t record_every = 500; ///< steps per record (stress averaged over them)
    std::size_t bins = 12;          ///< velocity-profile bins across the gap
    std::size_t blocks = 10;        ///< blocks of the steady-state analysis
    double settle_ratio = 1e-6;     ///< kinetic / potential energy of a settled bed
    std::size_t settle_max_steps = 4'000'000;
    std::size_t threads = 1;
    std::uint64_t seed = 1;
};

/// The demo preset: contacts 1000 x softer (K_n and k_t / 1000, K_d / sqrt(1000), which keeps
/// the restitution; t_c and so dt x 1000^{2/5}), the range where the factorial analysis of
/// ch. 1 (Table 1.2) finds the stiffnesses' effects small beside mu's; shorter run.
inline void apply_demo(Options& o) {
    const double s = 1000.0;
    o.kn = 3.44e9 / s;
    o.kd = 380.0 / std::sqrt(s);
    o.kt = 4.34e5 / s;
    o.dt = 2e-7 * std::pow(s, 0.4);
    o.discard = 0.3;
    o.sample = 0.6;
    o.record_every = 20;
    o.settle_max_steps = 400'000;
}

/// Refuses every bad option before a run starts (parameter, value, valid range).
inline void validate(const Options& o) {
    scenario::validate(o.geometry);
    check::positive("--kn", o.kn, "N m^-3/2");
    check::positive("--kd", o.kd, "N s m^-3/2");
    if (o.restitution != 0.0)
        check::in_range("--restitution", o.restitution, 1e-3, 1.0, true);
    check::positive("--kt", o.kt, "N/m");
    check::non_negative("--mu", o.mu);
    check::non_negative("--mu-wall", o.mu_wall);
    check::positive("--dt", o.dt, "s");
    check::finite("--top-speed", o.top_speed);
    check::finite("--bottom-speed", o.bottom_speed);
    if (o.top_speed == o.bottom_speed)
        throw InvalidParameter("--top-speed - --bottom-speed", 0.0, "non-zero m/s (a shear)");
    check::non_negative("--normal-load", o.normal_load, "N");
    check::non_negative("--discard", o.discard, "s");
    check::positive("--sample", o.sample, "s");
    check::at_least("--bins", static_cast<double>(o.bins), 2.0, "2");
    check::at_least("--blocks", static_cast<double>(o.blocks), 4.0, "4");
    const double records = std::floor(o.sample / (o.dt * static_cast<double>(o.record_every)));
    check::at_least("records in --sample (--sample / (--dt --record-every))", records,
                    static_cast<double>(o.blocks), "--blocks");
    check::in_range("--settle-ratio", o.settle_ratio, 1e-12, 1.0);
}

/// Mean free-particle mass [kg] and radius [m]; wall-particle mass [kg].
inline double sphere_mass(double diameter, double density) {
    return density * std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

/// Parameters per type pair. K_n scales with sqrt(R*) from the value for two mean free
/// particles (Hertz, 1.9: E* = 3 K_n / (4 sqrt(R*)) is what is fixed), so each pair of the
/// polydisperse bed and each wall contact has its own K_n. K_d is fixed per type pair, scaled
/// for the wall-free pair (mean sizes) as K_d ~ K_n^{3/5} m*^{2/5}, which keeps the
/// restitution at a given impact speed (the dimensionless form of (3.1): the damping enters
/// as K_d v / (K_n alpha_0) with alpha_0 = (m* v^2 / K_n)^{2/5}). k_t is the same for all.
inline TypePairTable<Model::params> pair_table(const Options& o) {
    const auto& g = o.geometry;
    const double r = 0.5 * g.particle_diameter, rw = 0.5 * g.wall_diameter;
    const double m = sphere_mass(g.particle_diameter, g.density);
    const double mw = sphere_mass(g.wall_diameter, g.density);
    const double r_ff = 0.5 * r, m_ff = 0.5 * m;
    const double r_fw = r * rw / (r + rw), m_fw = m * mw / (m + mw);
    const double modulus = 3.0 * o.kn / (4.0 * std::sqrt(r_ff));
    const double kn_fw = o.kn * std::sqrt(r_fw / r_ff);
    const double kd_fw = o.kd * std::pow(kn_fw / o.kn, 0.6) * std::pow(m_fw / m_ff, 0.4);
    const auto entry = [&](double kd, double mu) {
        Model::params p;
        p.normal = Hertz::from_modulus(modulus);
        p.damping = Viscoelastic::from_coefficient(kd);
        p.tangential = HistorySpring::from_stiffness(o.kt, mu);
        return p;
    };
    TypePairTable<Model::params> table(2);
    table.set(0, 0, entry(o.kd, o.mu));
    table.set(0, 1, entry(kd_fw, o.mu_wall));
    table.set(1, 1, entry(o.kd, o.mu_wall)); // never used: plates do not touch
    return table;
}

/// The run's configuration: the time-step check is t_c / 15 of the two smallest free
/// particles at 0.5 m/s (above the plate's landing speed while the bed settles), warned above.
inline SimulationConfig config(const Options& o, const ParticleStore& p) {
    const double r_ff = 0.25 * o.geometry.particle_diameter;
    SimulationConfig c;
    c.time_step = o.dt;
    c.gravity = Vec3(0, 0, -9.81);
    c.threads = o.threads;
    c.track_energy = false;
    c.time_step_check = TimeStepCheck::hertz_modulus(p, 3.0 * o.kn / (4.0 * std::sqrt(r_ff)), 0.5);
    c.time_step_check.warn_fraction = 1.0;
    c.time_step_check.reject_fraction = 1.5;
    return c;
}

/// The viscoelastic K_d [N s m^-3/2] with which two mean free particles (K_n = o.kn) colliding
/// head-on at |top_speed - bottom_speed| rebound with restitution e (scenario/binary_collision,
/// dt = t_c / 2000, damping limited): bisection on log K_d over [1e-6, 1e12], as e falls
/// monotonically with K_d. (3.1)'s damping makes e depend on the impact speed: the value holds
/// at that speed only.
inline double kd_for_restitution(const Options& o, double e) {
    const double r = 0.5 * o.geometry.particle_diameter;
    const double speed = std::abs(o.top_speed - o.bottom_speed);
    const double modulus = 3.0 * o.kn / (4.0 * std::sqrt(0.5 * r));
    scenario::CollisionSetup setup;
    setup.radius = r;
    setup.density = o.geometry.density;
    setup.impact_speed = speed;
    const double t_c =
        hertz_contact_time(0.5 * sphere_mass(2 * r, setup.density), 0.5 * r, modulus, speed);
    setup.time_step = t_c / 2000.0;
    setup.max_time = 20.0 * t_c;
    const auto restitution = [&](double kd) {
        Model::params p;
        p.normal = Hertz::from_modulus(modulus);
        p.damping = Viscoelastic::from_coefficient(kd);
        p.tangential = HistorySpring::from_stiffness(o.kt, o.mu);
        return scenario::simulate_collision<Model>(p, setup).restitution_normal;
    };
    double lo = std::log(1e-6), hi = std::log(1e12);
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (restitution(std::exp(mid)) > e ? lo : hi) = mid;
    }
    return std::exp(0.5 * (lo + hi));
}

/// Verlet skin [m]: a tenth of the mean free diameter.
inline double skin(const Options& o) {
    return 0.1 * o.geometry.particle_diameter;
}

} // namespace asperity::examples::shear
