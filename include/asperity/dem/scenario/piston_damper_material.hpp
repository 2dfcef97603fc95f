#pragma once
// The adhesive micro-powder of chapter 4 (Table 4.1) as the piston damper's default contact
// model: JKR with adhesion hysteresis (Gamma_a on loading, Gamma_r on unloading, ch. 4 §III.C)
// and Thornton-Yin tangential friction (4.11-4.13) with mu = 0.3, no viscous damping (the loop
// of the hysteretic JKR law is the dissipation the damper is designed around).
// Time step: Table 4.1 gives dt = 2 ns. The Rayleigh step (1.19, 1.20) of R = 40 um,
// rho = 2700 kg/m^3, G = 25.92 GPa, nu = 0.33 is pi d / (2 (0.1631 nu + 0.8766)) sqrt(rho / G)
// = 43.6 ns, so 2 ns is 0.046 dt_R: well inside the engine's warning fraction (0.2 dt_R).
// The same material for the free particles, the disc and the end walls (the seed gives one).
#include "asperity/core/type_pair_table.hpp"
#include "asperity/dem/contact.hpp"
#include "asperity/dem/contact/material.hpp"
#include "asperity/dem/scenario/piston_damper.hpp"

namespace asperity::dem::scenario {

/// Table 4.1's material.
struct AdhesivePowderMaterial {
    double youngs_modulus = 68.95e9;               ///< E [Pa], > 0
    double shear_modulus = 25.92e9;                ///< G [Pa], > 0
    double poisson_ratio = 0.33;                   ///< nu [-], [0, 0.5)
    double advancing_release_rate = 0.32;          ///< Gamma_a [J/m^2], > 0 (loading)
    double receding_release_rate = 3.2;            ///< Gamma_r [J/m^2], >= Gamma_a (unloading)
    double friction_coefficient = 0.3;             ///< mu [-], >= 0 (4.11, 4.13)
    static constexpr double seed_time_step = 2e-9; ///< Table 4.1's dt [s]

    [[nodiscard]] Elastic elastic() const {
        return Elastic::with_shear_modulus(youngs_modulus, poisson_ratio, shear_modulus);
    }
};

using PistonDamperModel = Contact<JkrHysteretic, NoDamping, ThorntonYin>;

/// The two-type table (free particles, wall) of the material: every pair the same law.
[[nodiscard]] inline TypePairTable<PistonDamperModel::params>
piston_damper_table(const AdhesivePowderMaterial& m) {
    const Elastic e = m.elastic();
    PistonDamperModel::params p;
    p.normal = JkrHysteretic::from_energy_release_rates(
        effective_youngs_modulus(e, e), m.advancing_release_rate, m.receding_release_rate);
    p.tangential = ThorntonYin::from_materials(e, e, m.friction_coefficient);
    TypePairTable<PistonDamperModel::params> table(2);
    table.set(PistonDamperCell::particle_type, PistonDamperCell::particle_type, p);
    table.set(PistonDamperCell::particle_type, PistonDamperCell::wall_type, p);
    table.set(PistonDamperCell::wall_type, PistonDamperCell::wall_type, p);
    return table;
}

} // namespace asperity::dem::scenario
