#pragma once
// Linear history spring with a Coulomb cap: F_t = -K_t s, |F_t| <= mu F_n (1.12, 1.15), where the
// tangential displacement s = integral of v_s dt (1.13) includes rotational sliding and is kept in
// the current tangent plane. After sliding the spring is truncated to the Coulomb limit
// (Cundall-Strack), so a reversal unloads from mu F_n. The untruncated literal reading of (1.15),
// min(|K_t s|, mu F_n) with s growing without bound, is a different model (a reversal would stay
// at mu F_n until s had been unwound): it is not what this law does.
// docs/contact-laws.md, tangential laws
#include "asperity/core/error.hpp"
#include "asperity/core/inline.hpp"
#include "asperity/dem/contact/concepts.hpp"
#include "asperity/dem/contact/tangential/detail/coulomb_spring.hpp"
#include <string_view>

namespace asperity::dem {

struct HistorySpring {
    static constexpr std::string_view name = "history"; ///< law_name.hpp
    struct params {
        double stiffness = 0.0;            ///< K_t [N/m] (1.12)
        double friction_coefficient = 0.0; ///< mu [-] (1.15)
    };
    /// displacement: s [m] of i relative to j, in the tangent plane; flips sign when i, j swap.
    struct state {
        StoredVec3 displacement{};
        [[nodiscard]] state swapped() const noexcept { return {negated(displacement)}; }
    };

    /// K_t [N/m] > 0 and mu >= 0.
    static params from_stiffness(double k_t, double friction_coefficient) {
        check::positive("k_t", k_t, "N/m");
        check::non_negative("friction_coefficient", friction_coefficient);
        return {k_t, friction_coefficient};
    }

    /// Force on i. friction_load: F [N] of the Coulomb limit mu F (Contact::friction_load);
    /// tangential_damping: eta_t [N s/m], adds -eta_t v_s while the spring sticks
    /// (detail::coulomb_spring_step). One contact (R = double, s: state&) or a lane group (R =
    /// lanes::Real, s: the lanes' states, lanes::StateRefs).
    template <class R, class S>
    [[nodiscard]] ASPERITY_HOT_INLINE static TangentialResultT<R>
    evaluate(const params& p, const ContactGeometryT<R>& g, const NormalResultT<R>&,
             const std::type_identity_t<R>& friction_load,
             const std::type_identity_t<R>& tangential_damping, S&& s) noexcept {
        const auto step = detail::tangential_spring(
            g, detail::advanced_displacement(lanes::load(s, &state::displacement), g),
            R(p.stiffness), tangential_damping,
            detail::coulomb_limit(R(p.friction_coefficient), friction_load));
        lanes::store(s, &state::displacement, step.displacement);
        return step.result;
    }
};

} // namespace asperity::dem
