#pragma once
// Thornton-Yin tangential force for adhesive (JKR) contacts (chapter 4 section III.B; Thornton
// 1991, Thornton and Yin 1991). Two stages, recorded in state.peeled:
//  1. Peeling. Mindlin's no-slip spring T = 8 G* a delta (4.8), with the contact radius shrunk
//     by the tangential force (Savkoor and Briggs, 4.9, '+' root):
//        a^3 = 3R*/(4E*) [P + 2P_c + (4 P P_c + 4 P_c^2 - T^2 E*/(4 G*))^{1/2}],
//     solved self-consistently with T by default; the seed's explicit use of the previous
//     step's |T| (state.previous_force) is available as PeelingRadius::previous_step.
//     Peeling is complete when |T| reaches T_c = 4 [(P P_c + P_c^2) G*/E*]^{1/2} (4.10), where
//     the root of (4.9) vanishes (or when a falling load makes T_c drop below the previous |T|).
//  2. Peeled. The contact behaves as a non-adhesive one of radius a_p^3 = 3R*(P + 2P_c)/(4E*)
//     ((4.9) at T = T_c, so a is continuous at peeling): T = 8 G* a_p delta, limited by the
//     sliding force with Cundall-Strack truncation, where the sliding force is
//        P <  -0.3 P_c:  T_s = mu P' (1 - (P' - P)/(3P'))^{3/2}  (4.11),
//                        P' = P + 2P_c + 2 (P P_c + P_c^2)^{1/2}  (4.12);
//        P >= -0.3 P_c:  T_s = mu (P + 2 P_c)  (4.13).
//     If T_c > T_s (light loads: Table 4.1 with mu = 0.3 at P = 0.5 P_c has T_c = 2.19 P_c,
//     T_s = 0.75 P_c) the force drops from T_c to T_s when peeling completes, the static peak
//     of an adhesive contact; otherwise it rises on continuously to T_s. The two sliding laws cross
//     at P = -0.3252 P_c, so the seed's switch at -0.3 P_c leaves a jump of 0.89 % in T_s there.
//     Peeling is not undone while the contact lasts.
// P is the elastic (JKR) normal load NormalResult::force and P_c its pull_off_force; with a
// non-adhesive normal law (P_c = 0) the contact is peeled from the start and the law is Mindlin's
// 8 G* a with Coulomb limit mu P. Tangential damping eta_t adds -eta_t v_s while the spring
// sticks and does not enter (4.9, 4.10), which use the elastic force.
#include "asperity/core/error.hpp"
#include "asperity/core/inline.hpp"
#include "asperity/dem/contact/concepts.hpp"
#include "asperity/dem/contact/material.hpp"
#include "asperity/dem/contact/normal/detail/jkr_curve.hpp"
#include "asperity/dem/contact/tangential/detail/coulomb_spring.hpp"

#include <cmath>
#include <limits>
#include <string_view>

namespace asperity::dem {

struct ThorntonYin {
    static constexpr std::string_view name = "thornton-yin"; ///< law_name.hpp
    /// How the contact radius of (4.9) is found while peeling. self_consistent (default): solves
    /// T = 8 G* a(T) delta with (4.9) every step (safeguarded Newton), so peeling completes at
    /// delta_c = T_c / (8 G* a_p) to within one step. previous_step: with the last step's |T|,
    /// as the seed prescribes. That explicit lag is unstable close to T_c (its gain
    /// 8 G* delta |da/dT| exceeds 1 as the root of (4.9) closes): T oscillates and peeling
    /// completes early, the more so the finer the step (0.95 delta_c at 2000 steps to delta_c,
    /// 0.92 at 20000; docs/contact-laws.md, tangential laws). Kept to reproduce the seed.
    enum class PeelingRadius { previous_step, self_consistent };

    struct params {
        double effective_youngs_modulus = 0.0; ///< E* [Pa] (4.3)
        double effective_shear_modulus = 0.0;  ///< G* [Pa] (4.4)
        double friction_coefficient = 0.0;     ///< mu [-] (4.11, 4.13)
        PeelingRadius radius = PeelingRadius::self_consistent;
    };
    /// displacement: delta [m] of i relative to j in the tangent plane (flips sign when i, j
    /// swap); previous_force: |T| [N] of the last step's spring (swap-invariant); peeled: peeling
    /// complete (swap-invariant).
    struct state {
        StoredVec3 displacement{};
        double previous_force = 0.0;
        bool peeled = false;
        [[nodiscard]] state swapped() const noexcept {
            return {negated(displacement), previous_force, peeled};
        }
    };

    /// E* [Pa] > 0, G* [Pa] > 0, mu >= 0.
    static params from_moduli(double effective_youngs_modulus, double effective_shear_modulus,
                              double friction_coefficient,
                              PeelingRadius radius = PeelingRadius::self_consistent) {
        check::positive("effective_youngs_modulus", effective_youngs_modulus, "Pa");
        check::positive("effective_shear_modulus", effective_shear_modulus, "Pa");
        check::non_negative("friction_coefficient", friction_coefficient);
        return {effective_youngs_modulus, effective_shear_modulus, friction_coefficient, radius};
    }
    /// E* and G* of two materials (4.3, 4.4).
    static params from_materials(const Elastic& a, const Elastic& b, double friction_coefficient,
                                 PeelingRadius radius = PeelingRadius::self_consistent) {
        return from_moduli(effective_youngs_modulus(a, b), effective_shear_modulus(a, b),
                           friction_coefficient, radius);
    }

    /// Force on i; friction_load is unused (the law works with the elastic load P, see above).
    [[nodiscard]] ASPERITY_HOT_INLINE static TangentialResult
    evaluate(const params& p, const ContactGeometry& g, const NormalResult& normal, double,
             double tangential_damping, state& s) noexcept {
        const double load = normal.force;
        const double pull_off = normal.pull_off_force;
        const double e_star = p.effective_youngs_modulus;
        const double g_star = p.effective_shear_modulus;
        const double radius_factor = 3.0 * g.effective_radius / (4.0 * e_star); // a^3 per load
        // P P_c + P_c^2 >= 0 on the JKR curve (P >= -P_c); max() only absorbs round-off.
        const double bond = std::max(load * pull_off + pull_off * pull_off, 0.0);
        const Vec3 advanced = detail::advanced_displacement(s.displacement, g);
        TangentialResult r;
        if (!s.peeled) {
            const double a = peeling_radius(p, radius_factor, load, pull_off, bond, advanced.norm(),
                                            s.previous_force);
            if (a > 0.0) {
                const double stiffness = 8.0 * g_star * a; // (4.8)
                r = detail::limited_tangential_spring(g, advanced, stiffness, tangential_damping,
                                                      std::numeric_limits<double>::infinity(),
                                                      s.displacement);
                s.previous_force = stiffness * to_vec3(s.displacement).norm();
                return r;
            }
            s.peeled = true;
        }
        const double equivalent_load = std::max(load + 2.0 * pull_off, 0.0);
        const double stiffness = 8.0 * g_star * std::cbrt(radius_factor * equivalent_load);
        r = detail::limited_tangential_spring(g, advanced, stiffness, tangential_damping,
                                              sliding_force(p, load, pull_off), s.displacement);
        s.previous_force = stiffness * to_vec3(s.displacement).norm();
        return r;
    }

    /// T_s [N] once peeled: mu times (4.11, 4.12) for P < -0.3 P_c, else mu (P + 2 P_c) (4.13).
    [[nodiscard]] static double sliding_force(const params& p, double load,
                                              double pull_off) noexcept {
        return p.friction_coefficient * detail::thornton_yin_friction_load(load, pull_off);
    }

private:
    /// Contact radius a [m] while peeling at tangential displacement |delta| [m], or 0 when
    /// peeling completes (|T| would reach T_c). bond = P P_c + P_c^2.
    [[nodiscard]] static double peeling_radius(const params& p, double radius_factor, double load,
                                               double pull_off, double bond, double delta,
                                               double previous_force) noexcept {
        const double e_star = p.effective_youngs_modulus;
        const double g_star = p.effective_shear_modulus;
        const double critical = 4.0 * std::sqrt(bond * g_star / e_star); // T_c (4.10)
        const double base = load + 2.0 * pull_off;
        if (p.radius == PeelingRadius::previous_step) {
            const double root = 4.0 * bond - previous_force * previous_force * e_star /
                                                 (4.0 * g_star); // (4.9) with last step's T
            if (root < 0.0)
                return 0.0;
            const double a = std::cbrt(radius_factor * (base + std::sqrt(root)));
            return 8.0 * g_star * a * delta < critical ? a : 0.0;
        }
        // Self-consistent: T = 8 G* a(T) delta with (4.9), solved for u = root of (4.9), where
        //   h(u) = (4G*/E*)(4 bond - u^2) - (8 G* delta)^2 (radius_factor (base + u))^{2/3} = 0
        // (the first term is T^2). h falls monotonically from T_c^2 - (8 G* a_p delta)^2 at
        // u = 0 to -(8 G* a_0 delta)^2 at u = 2 sqrt(bond): a root exists iff not yet peeled.
        const double stretch = 8.0 * g_star * delta;
        const double shear_ratio = 4.0 * g_star / e_star;
        const auto h = [&](double u) {
            return shear_ratio * (4.0 * bond - u * u) -
                   stretch * stretch * std::pow(radius_factor * (base + u), 2.0 / 3.0);
        };
        if (h(0.0) <= 0.0)
            return 0.0;
        // Safeguarded Newton from last step's root (2-3 iterations along a smooth ramp).
        double lo = 0.0;
        double hi = 2.0 * std::sqrt(bond);
        const double scale = hi;
        double u =
            std::sqrt(std::max(4.0 * bond - previous_force * previous_force / shear_ratio, 0.0));
        for (int iteration = 0; iteration < 100; ++iteration) {
            const double value = h(u);
            (value > 0.0 ? lo : hi) = u;
            const double slope =
                -2.0 * shear_ratio * u - 2.0 / 3.0 * stretch * stretch * radius_factor *
                                             std::pow(radius_factor * (base + u), -1.0 / 3.0);
            const double newton = u - value / slope;
            const double next = newton >= lo && newton <= hi ? newton : 0.5 * (lo + hi);
            const bool converged = std::abs(next - u) <= 1e-15 * scale;
            u = next;
            if (converged || value == 0.0)
                break;
        }
        return std::cbrt(radius_factor * (base + u));
    }
};

} // namespace asperity::dem
