#pragma once
// Mindlin's no-slip tangential stiffness in incremental form: dF_t = -K_t a ds_t, |F_t| <= mu F
// (4.8 with K_t = 8 G*, 1.14, 1.15), a the contact radius of the normal law (Hertz: a =
// sqrt(R* alpha), 1.8). The state keeps the elastic tangential force, carried into the current
// tangent plane each step as HistorySpring carries its displacement, and truncated at the
// Coulomb limit (Cundall-Strack). A change of a changes the stiffness of the next increments,
// not the force already stored; there is no unloading correction (MindlinRescale has one).
// docs/contact-laws.md, Mindlin
#include "asperity/core/error.hpp"
#include "asperity/core/inline.hpp"
#include "asperity/dem/contact/concepts.hpp"
#include "asperity/dem/contact/tangential/detail/coulomb_spring.hpp"

#include <algorithm>
#include <string_view>

namespace asperity::dem {

namespace detail {

/// What an incremental Mindlin law does with its stored force when the contact radius shrinks.
enum class Unloading {
    none,   ///< nothing (Mindlin)
    rescale ///< F *= a / a_old before the increment (MindlinRescale; LAMMPS mindlin_rescale/force)
};

/// Parameters, state and factories of the incremental Mindlin laws (Mindlin, MindlinRescale).
struct MindlinBase {
    struct params {
        double stiffness = 0.0;            ///< K_t [N/m^2]: increment dF = -K_t a ds (1.14, 4.8)
        double friction_coefficient = 0.0; ///< mu [-] (1.15)
    };
    /// force: elastic tangential force F [N] on i, in the tangent plane; flips sign when i and j
    /// swap. contact_radius: a [m] of the step that stored it (the energy |F|^2 / (2 K_t a), and
    /// MindlinRescale's unloading correction); kept by a swap.
    struct state {
        StoredVec3 force{};
        double contact_radius = 0.0;
        [[nodiscard]] state swapped() const noexcept { return {negated(force), contact_radius}; }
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
};

/// One step of the incremental Mindlin law, with k = K_t a:
///  1. F_old carried into the current tangent plane (rotate_into_tangent_plane, |F| kept);
///  2. with Unloading::rescale and a < a_old, F *= a / a_old;
///  3. F -= k v_s dt, then the Coulomb limit and dashpot of limited_elastic_step.
/// Energies: elastic |F|^2 / (2k) after the step. Dissipated, each >= 0: the truncation and
/// dashpot terms of limited_elastic_step, plus what the carried force loses in elastic energy
/// by the change of radius, E_old - |F_carried|^2 / (2k) when that is positive (a growing
/// contact stiffens under the same force; MindlinRescale's unloading correction). When it is
/// negative (Mindlin, a shrinking contact: the same force on a softer spring) the law creates
/// that energy; it is not dissipation and is reported nowhere, so an energy budget shows it.
template <Unloading U>
struct IncrementalMindlin : MindlinBase {
    /// Force on i; arguments as HistorySpring::evaluate.
    [[nodiscard]] ASPERITY_HOT_INLINE static TangentialResult
    evaluate(const params& p, const ContactGeometry& g, const NormalResult& normal,
             double friction_load, double tangential_damping, state& s) noexcept {
        const double a = normal.contact_radius;
        const double a_old = s.contact_radius;
        const double k = p.stiffness * a;
        const double k_old = p.stiffness * a_old;
        const Vec3 stored = to_vec3(s.force);
        Vec3 carried = rotate_into_tangent_plane(stored, g.normal);
        if (U == Unloading::rescale && a < a_old)
            carried *= a / a_old;
        const double before = k_old > 0.0 ? 0.5 * stored.squaredNorm() / k_old : 0.0;
        const double after = k > 0.0 ? 0.5 * carried.squaredNorm() / k : 0.0;
        const auto step = limited_elastic_step<History::force>(
            Vec3(carried - (k * g.dt) * g.sliding_velocity), g.sliding_velocity, k,
            tangential_damping, coulomb_limit(p.friction_coefficient, friction_load), g.dt);
        s.force = to_stored(step.displacement);
        s.contact_radius = a;
        return {step.force, step.elastic_energy, step.dissipated + std::max(before - after, 0.0),
                step.at_limit};
    }
};

} // namespace detail

/// Incremental Mindlin without unloading correction (LAMMPS mindlin/force); see the top of file.
struct Mindlin : detail::IncrementalMindlin<detail::Unloading::none> {
    static constexpr std::string_view name = "mindlin"; ///< law_name.hpp
};

} // namespace asperity::dem
