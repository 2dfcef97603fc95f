#pragma once
// Dimensionless force ratios of a particle in a fluid (seed ch. 1 §III, (1.22)-(1.27), Tables
// 1.3-1.4) and the size of the adhesion paradox (ch. 1 §IV.C). With the forces
//   gravity   pi R^3 rho g,     viscous  eta R v,     inertial  rho R^2 v^2,
//   adhesive  f_r gamma R,
// the ratios are exactly the seed's quotients of these (the factor pi on gravity and the
// absence of 4/3 are the seed's). Table 1.4 evaluates them with R equal to the tabulated
// "particle diameter" and prints the order of magnitude 10^floor(log10 ratio): that reading
// reproduces all 36 printed entries, while R = d/2 or rounding to the nearest power does not.
#include "asperity/core/error.hpp"

#include <cmath>
#include <numbers>

namespace asperity::dem::scenario {

/// The material and flow of Table 1.3 (defaults: glass particles in air).
struct ForceRatioMaterial {
    double density = 2200.0;          ///< rho, solid density [kg/m^3]
    double fluid_viscosity = 1.82e-5; ///< eta, fluid viscosity [Pa s]
    double surface_energy = 0.10;     ///< gamma, solid surface energy [J/m^2]
    double roughness_factor = 0.001;  ///< f_r, surface roughness factor [-]
    double gravity = 9.81;            ///< g, gravitational acceleration [m/s^2]
    double velocity = 0.01;           ///< v, characteristic velocity [m/s]

    /// Throws InvalidParameter naming the first property that is not finite and positive.
    void validate() const {
        check::positive("density", density, "kg/m^3");
        check::positive("fluid_viscosity", fluid_viscosity, "Pa s");
        check::positive("surface_energy", surface_energy, "J/m^2");
        check::positive("roughness_factor", roughness_factor, "(unitless)");
        check::positive("gravity", gravity, "m/s^2");
        check::positive("velocity", velocity, "m/s");
    }
};

/// The six ratios (1.22)-(1.27), all dimensionless.
struct ForceRatios {
    double gravity_viscous = 0.0;   ///< (1.22) pi R^3 rho g / (eta R v)
    double inertial_viscous = 0.0;  ///< (1.23) rho R^2 v^2 / (eta R v)
    double gravity_inertial = 0.0;  ///< (1.24) pi R^3 rho g / (rho R^2 v^2)
    double adhesive_viscous = 0.0;  ///< (1.25) f_r gamma R / (eta R v)
    double adhesive_inertial = 0.0; ///< (1.26) f_r gamma R / (rho R^2 v^2)
    double adhesive_gravity = 0.0;  ///< (1.27) f_r gamma R / (pi R^3 rho g)
};

/// The ratios (1.22)-(1.27) for the particle size R [m] > 0 (the R of the seed's formulas;
/// Table 1.4 puts its tabulated size here). Throws InvalidParameter for a bad size or material.
[[nodiscard]] inline ForceRatios force_ratios(const ForceRatioMaterial& m, double size) {
    m.validate();
    check::positive("size", size, "m");
    const double gravity = std::numbers::pi * size * size * size * m.density * m.gravity;
    const double viscous = m.fluid_viscosity * size * m.velocity;
    const double inertial = m.density * size * size * m.velocity * m.velocity;
    const double adhesive = m.roughness_factor * m.surface_energy * size;
    return {gravity / viscous,  inertial / viscous,  gravity / inertial,
            adhesive / viscous, adhesive / inertial, adhesive / gravity};
}

/// Which form of Hamaker's sphere-sphere force F = c A R* / z0^2 (R* = R/2 for equal spheres).
enum class HamakerForm {
    derivative_of_1_30, ///< c = 1/6: -dW/dz of (1.30), as dem/contact/adhesion/hamaker.hpp
    printed_1_31,       ///< c = 1/12: (1.31) as printed (a factor 2 smaller)
};

/// The inputs of the adhesion-paradox size (defaults: silica, a 3 Å contact separation).
struct AdhesionParadoxInput {
    double hamaker_constant = 6.5e-20; ///< A [J]
    double separation = 3e-10;         ///< z0, the gap of touching spheres [m] (§IV.A: 3 Å)
    double density = 2200.0;           ///< rho [kg/m^3]
    double gravity = 9.81;             ///< g [m/s^2]
};

/// The sphere diameter D [m] at which the London force between two equal touching spheres,
/// c A R* / z0^2 with R* = D/4, equals one sphere's weight (pi/6) D^3 rho g (§IV.C):
///   D = sqrt(3 c A / (2 pi rho g z0^2)).
/// The seed's 1.6 mm for silica is the c = 1/6 form (1.63 mm); (1.31) as printed gives 1.15 mm.
[[nodiscard]] inline double adhesion_paradox_diameter(const AdhesionParadoxInput& in,
                                                      HamakerForm form) {
    check::positive("hamaker_constant", in.hamaker_constant, "J");
    check::positive("separation", in.separation, "m");
    check::positive("density", in.density, "kg/m^3");
    check::positive("gravity", in.gravity, "m/s^2");
    const double c = form == HamakerForm::derivative_of_1_30 ? 1.0 / 6.0 : 1.0 / 12.0;
    return std::sqrt(
        3.0 * c * in.hamaker_constant /
        (2.0 * std::numbers::pi * in.density * in.gravity * in.separation * in.separation));
}

} // namespace asperity::dem::scenario
