#pragma once
// The elastic-plastic spring shared by every history-dependent tangential, rolling and twisting
// law: a stored displacement (or angle) kept in the current tangent plane, a linear spring with
// an optional dashpot, and a Coulomb-type limit with Cundall-Strack truncation of the spring.
// One implementation serves HistorySpring (1.12, 1.15), ThorntonYin after peeling (4.11, 4.13),
// EpsdRolling and TwistingSpring, and (keeping the elastic force instead of the displacement)
// the incremental Mindlin laws; each law only supplies stiffness and limit.
#include "asperity/core/inline.hpp"
#include "asperity/core/stored_vector.hpp"
#include "asperity/core/vector.hpp"
#include "asperity/dem/contact/geometry.hpp"
#include "asperity/dem/contact/result.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

namespace asperity::dem::detail {

/// The stored tangential vector `s` rotated into the plane normal to `n`, magnitude preserved:
/// when the contact normal turns, the spring turns with it instead of losing its normal part.
/// A spring exactly along n (a 90 degree turn in one step) has no tangential direction and is
/// dropped. V: Vec3, or lanes::Vec for a lane group.
template <class V>
[[nodiscard]] ASPERITY_HOT_INLINE V rotate_into_tangent_plane(const V& s, const V& n) noexcept {
    using R = lanes::RealOf<V>;
    const R along = s.dot(n);
    const V projected = s - along * n;
    const R stored_squared = s.squaredNorm();
    // The scale is 1/sqrt(1 - e), e = (s.n)^2 / |s|^2, tiny unless the normal turned far in one
    // step: then its series to e^4 is exact to round-off (the next term is below 1e-19 for
    // e < 2^-12), and costs one division instead of a division and a square root. (A spring of
    // zero length gives e = NaN and takes the exact branch.)
    const R e = along * along / stored_squared;
    const auto exact = !(e < 0x1p-12);
    V r = projected * R(1.0 + e * (0.5 + e * (0.375 + e * (0.3125 + e * 0.2734375))));
    if (lanes::any(exact)) {
        const R length_squared = projected.squaredNorm();
        const V turned = lanes::select(length_squared == 0.0, lanes::zero<V>(),
                                       V(projected * lanes::sqrt(stored_squared / length_squared)));
        r = lanes::select(exact, turned, r);
    }
    return r;
}

/// Coulomb limit mu F [N] (1.15, 3.2) of the friction load F (Contact::friction_load, >= 0).
template <class R>
[[nodiscard]] ASPERITY_HOT_INLINE R coulomb_limit(const R& friction_coefficient,
                                                  const R& friction_load) noexcept {
    return friction_coefficient * lanes::max(friction_load, R(0.0));
}

/// How a Coulomb-limited elastic element keeps its history.
enum class History {
    displacement, ///< x, elastic force -k x (HistorySpring, ThorntonYin, the rolling springs)
    force,        ///< the elastic force F itself, advanced by -k dx (Mindlin, MindlinRescale)
};

/// One step of the spring. V is Vec3 (tangential displacement, rolling angle) or double
/// (twisting angle about n), or their lane types.
template <class V>
struct SpringStep {
    using R = lanes::RealOf<V>;
    V force;                ///< -k x - eta v, limited to `limit` (force or torque on i)
    V displacement;         ///< the new history after truncation: x, or F (History::force)
    R elastic_energy = 0.0; ///< 1/2 k |x|^2 = |F|^2 / (2k) after truncation [J]
    R dissipated = 0.0;     ///< [J] this step: truncated spring energy or dashpot work
    lanes::MaskOf<R> at_limit{false}; ///< the force reached the limit (sliding / mobilisation)
};

/// Advances the elastic element to `stored` (already rotated into the current plane and advanced
/// by the step: x + v dt, or F - k v dt) and applies the limit:
///  - elastic force |F| > limit: sliding. The history is truncated to |F| = limit (Cundall and
///    Strack 1979) so that a reversal unloads elastically from the limit; the dashpot is inactive
///    while sliding (as in LIGGGHTS and Ai et al. 2011). Dissipated: the work the bodies do on
///    the element in the step, the trapezoid -(F_old + F) . v dt / 2 of the forces they feel,
///    minus the change of its elastic energy. That is the energy removed by the truncation,
///    (|F_trial|^2 - limit^2) / (2k), less (F_trial - F) . v dt / 2: at steady sliding exactly
///    limit * slip (the truncated energy alone adds 1/2 k slip^2 per step, which the bodies never
///    lose: with limit 0 it booked (k v dt)^2 / (2k) a step for a contact that does nothing). It
///    is >= 0, because |F_old| <= limit.
///  - otherwise the dashpot adds -eta v; if that pushes |F| above the limit, F is scaled back to
///    the limit (Coulomb never exceeded) without touching the spring, which is still below its
///    limit. Dissipated: the work of the non-elastic part, -(F_total - F) . v dt, which is >= 0.
/// A zero stiffness stores no energy: a displacement then gives no force and is never truncated;
/// a stored force is kept (and limited) as it is.
template <History H, class V>
[[nodiscard]] ASPERITY_HOT_INLINE SpringStep<V>
limited_elastic_step(const V& stored, const V& velocity, const lanes::RealOf<V>& stiffness,
                     const lanes::RealOf<V>& damping, const lanes::RealOf<V>& limit,
                     double dt) noexcept {
    using R = lanes::RealOf<V>;
    using lanes::select;
    constexpr bool spring = H == History::displacement;
    const R stretched = lanes::squared_magnitude(stored);
    // Compared squared: a sticking contact (the common case) needs no square root.
    R force_squared = stretched;
    R energy;
    if constexpr (spring) {
        force_squared = stiffness * stiffness * stretched;
        energy = 0.5 * stiffness * stretched;
    } else {
        energy = select(stiffness > 0.0, R(0.5 * stretched / stiffness), R(0.0));
    }
    const auto sliding = force_squared > limit * limit;
    SpringStep<V> r{spring ? V(-stiffness * stored) : stored, stored, energy, 0.0, sliding};
    if (lanes::any(sliding)) {
        const V truncated =
            stored * R(limit / ((spring ? stiffness : R(1.0)) * lanes::sqrt(stretched)));
        const R truncated_energy =
            spring ? R(0.5 * limit * limit / stiffness)
                   : select(stiffness > 0.0, R(0.5 * limit * limit / stiffness), R(0.0));
        r.displacement = select(sliding, truncated, stored);
        r.force = select(sliding, spring ? V(-stiffness * truncated) : truncated, r.force);
        r.elastic_energy = select(sliding, truncated_energy, r.elastic_energy);
        // The truncation removes energy - truncated_energy from the spring, but the bodies feel
        // the truncated force, not the trial one: half their difference times the step's
        // travel is work the integrator never did, and is not dissipation.
        const V trial_force = spring ? V(-stiffness * stored) : stored;
        const R unapplied = 0.5 * lanes::dot(V(trial_force - r.force), velocity) * dt;
        r.dissipated = select(sliding, R(energy - truncated_energy + unapplied), R(0.0));
    }
    const auto damped = !sliding && damping > 0.0;
    if (lanes::any(damped)) {
        V force = r.force - damping * velocity;
        const R total_squared = lanes::squared_magnitude(force);
        const auto capped = total_squared > limit * limit;
        force = select(capped, V(force * R(limit / lanes::sqrt(total_squared))), force);
        const V viscous = spring ? V(force + stiffness * stored) : V(force - stored);
        r.force = select(damped, force, r.force);
        r.at_limit = r.at_limit || (damped && capped);
        r.dissipated = select(damped, R(-lanes::dot(viscous, velocity) * dt), r.dissipated);
    }
    return r;
}

/// The spring of a displacement history (limited_elastic_step with History::displacement).
template <class V>
[[nodiscard]] ASPERITY_HOT_INLINE SpringStep<V>
coulomb_spring_step(const V& displacement, const V& velocity, const lanes::RealOf<V>& stiffness,
                    const lanes::RealOf<V>& damping, const lanes::RealOf<V>& limit,
                    double dt) noexcept {
    return limited_elastic_step<History::displacement>(displacement, velocity, stiffness, damping,
                                                       limit, dt);
}

/// The previous step's tangential displacement carried into this step's tangent plane and
/// advanced by the sliding velocity, s + v_s dt (1.13); v_s includes rotation.
template <class R>
[[nodiscard]] ASPERITY_HOT_INLINE lanes::VecOf<R>
advanced_displacement(const lanes::VecOf<R>& s, const ContactGeometryT<R>& g) noexcept {
    using V = lanes::VecOf<R>;
    return V(rotate_into_tangent_plane(s, g.normal) + g.sliding_velocity * R(g.dt));
}
[[nodiscard]] ASPERITY_HOT_INLINE Vec3 advanced_displacement(const StoredVec3& s,
                                                             const ContactGeometry& g) noexcept {
    return advanced_displacement(to_vec3(s), g);
}

/// A tangential law's spring step: its result, and the new history.
template <class R>
struct TangentialSpring {
    TangentialResultT<R> result;
    lanes::VecOf<R> displacement;
};

/// coulomb_spring_step for a tangential law: `advanced` from advanced_displacement().
template <class R>
[[nodiscard]] ASPERITY_HOT_INLINE TangentialSpring<R>
tangential_spring(const ContactGeometryT<R>& g, const lanes::VecOf<R>& advanced, const R& stiffness,
                  const R& damping, const R& limit) noexcept {
    const auto step =
        coulomb_spring_step(advanced, g.sliding_velocity, stiffness, damping, limit, g.dt);
    return {{step.force, step.elastic_energy, step.dissipated, step.at_limit}, step.displacement};
}
/// The same with the new history written to `displacement`.
[[nodiscard]] ASPERITY_HOT_INLINE TangentialResult
limited_tangential_spring(const ContactGeometry& g, const Vec3& advanced, double stiffness,
                          double damping, double limit, StoredVec3& displacement) noexcept {
    const auto step = tangential_spring(g, advanced, stiffness, damping, limit);
    displacement = to_stored(step.displacement);
    return step.result;
}

} // namespace asperity::dem::detail
