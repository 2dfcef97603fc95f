#pragma once
// Elastic-plastic spring-dashpot (EPSD) rolling resistance (Ai et al. 2011, "model C"; the
// stiffness of LIGGGHTS' epsd2): a rotational spring on the accumulated rolling angle,
//   M_r = -k_r theta_r - C_r omega_r,   k_r = k_t R*^2,   |M_r| <= mu_r R* F_n,
// with theta_r = integral of omega_r dt (rolling/detail/relative_rotation) kept in the current
// tangent plane. At the limit (full mobilisation) the spring is truncated to mu_r R* F_n, so a
// reversal unloads elastically, and the dashpot is off (Ai's phi_d = 0); the shared
// detail::coulomb_spring_step does exactly this for the tangential springs as well.
#include "asperity/core/error.hpp"
#include "asperity/core/inline.hpp"
#include "asperity/dem/contact/concepts.hpp"
#include "asperity/dem/contact/rolling/detail/relative_rotation.hpp"
#include "asperity/dem/contact/tangential/detail/coulomb_spring.hpp"
#include <string_view>

namespace asperity::dem {

struct EpsdRolling {
    static constexpr std::string_view name = "epsd"; ///< law_name.hpp
    struct params {
        double rolling_friction = 0.0;     ///< mu_r [-]: |M_r| <= mu_r R* F_n
        double tangential_stiffness = 0.0; ///< k_t [N/m]; k_r = k_t R*^2 [N m/rad]
        double viscous_damping = 0.0;      ///< C_r [N m s/rad]; Ai: eta_r 2 sqrt(I_r k_r)
    };
    /// angle: elastic rolling angle theta_r [rad] of i relative to j, in the tangent plane;
    /// flips sign when i and j swap.
    struct state {
        StoredVec3 angle{};
        [[nodiscard]] state swapped() const noexcept { return {negated(angle)}; }
    };

    /// mu_r >= 0, k_t > 0 [N/m], C_r >= 0 [N m s/rad].
    static params from_stiffness(double rolling_friction, double tangential_stiffness,
                                 double viscous_damping = 0.0) {
        check::non_negative("rolling_friction", rolling_friction);
        check::positive("tangential_stiffness", tangential_stiffness, "N/m");
        check::non_negative("viscous_damping", viscous_damping, "N m s/rad");
        return {rolling_friction, tangential_stiffness, viscous_damping};
    }

    /// Torque on i; friction_load is F [N] of Contact::friction_load (no resistance in tension).
    [[nodiscard]] ASPERITY_HOT_INLINE static RollingResult
    evaluate(const params& p, const ContactGeometry& g, const NormalResult&, double friction_load,
             state& s) noexcept {
        const double r_eff = g.effective_radius;
        const Vec3 w = detail::rolling_angular_velocity(g);
        const Vec3 advanced =
            detail::rotate_into_tangent_plane(to_vec3(s.angle), g.normal) + w * g.dt;
        const auto step = detail::coulomb_spring_step(
            advanced, w, p.tangential_stiffness * r_eff * r_eff, p.viscous_damping,
            detail::coulomb_limit(p.rolling_friction * r_eff, friction_load), g.dt);
        s.angle = to_stored(step.displacement);
        return {step.force, step.elastic_energy, step.dissipated};
    }
};

} // namespace asperity::dem
