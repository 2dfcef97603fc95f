#pragma once
// Mindlin-type tangential spring scaled by the contact radius: F_t = -K_t a s, |F_t| <= mu F_n
// (1.14, 1.15), a from the normal law (Hertz: a = sqrt(R* alpha), 1.8). Same tangent-plane
// rotation and Cundall-Strack truncation as HistorySpring; the stiffness K_t a follows a as the
// load changes. With K_t = 8 G* it is Mindlin's no-slip stiffness (4.8).
#include "asperity/core/error.hpp"
#include "asperity/core/inline.hpp"
#include "asperity/dem/contact/concepts.hpp"
#include "asperity/dem/contact/tangential/detail/coulomb_spring.hpp"

namespace asperity::dem {

struct Mindlin {
    struct params {
        double stiffness = 0.0;            ///< K_t [N/m^2]: force K_t a s (1.14)
        double friction_coefficient = 0.0; ///< mu [-] (1.15)
    };
    /// displacement: s [m] of i relative to j, in the tangent plane; flips sign when i, j swap.
    struct state {
        detail::StoredVector displacement{};
        [[nodiscard]] state swapped() const noexcept { return {detail::negated(displacement)}; }
    };

    /// K_t [N/m^2] > 0 and mu >= 0.
    static params from_stiffness(double k_t, double friction_coefficient) {
        check::positive("k_t", k_t, "N/m^2");
        check::non_negative("friction_coefficient", friction_coefficient);
        return {k_t, friction_coefficient};
    }
    /// Mindlin's no-slip stiffness K_t = 8 G* (4.8), G* [Pa] from (4.4).
    static params from_shear_modulus(double effective_shear_modulus, double friction_coefficient) {
        check::positive("effective_shear_modulus", effective_shear_modulus, "Pa");
        check::non_negative("friction_coefficient", friction_coefficient);
        return {8.0 * effective_shear_modulus, friction_coefficient};
    }

    /// Force on i; arguments as HistorySpring::evaluate.
    [[nodiscard]] ASPERITY_HOT_INLINE static TangentialResult
    evaluate(const params& p, const ContactGeometry& g, const NormalResult& normal,
             double normal_force, double tangential_damping, state& s) noexcept {
        return detail::limited_tangential_spring(
            g, detail::advanced_displacement(s.displacement, g),
            p.stiffness * normal.contact_radius, tangential_damping,
            detail::coulomb_limit(p.friction_coefficient, normal_force), s.displacement);
    }
};

} // namespace asperity::dem
