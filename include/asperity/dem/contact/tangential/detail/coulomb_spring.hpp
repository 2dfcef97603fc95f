#pragma once
// The elastic-plastic spring shared by every history-dependent tangential, rolling and twisting
// law: a stored displacement (or angle) kept in the current tangent plane, a linear spring with
// an optional dashpot, and a Coulomb-type limit with Cundall-Strack truncation of the spring.
// One implementation serves HistorySpring (1.12, 1.15), Mindlin (1.14), ThorntonYin after peeling
// (4.11, 4.13), EpsdRolling and TwistingSpring; each law only supplies stiffness and limit.
#include "asperity/core/inline.hpp"
#include "asperity/core/vector.hpp"
#include "asperity/dem/contact/geometry.hpp"
#include "asperity/dem/contact/result.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

namespace asperity::dem::detail {

/// Vector history in a contact state: Eigen's Vec3 is not trivially copyable, which the state
/// of every law must be (concepts.hpp), so states store plain x, y, z.
using StoredVector = std::array<double, 3>;
[[nodiscard]] ASPERITY_HOT_INLINE Vec3 load(const StoredVector& v) noexcept {
    return {v[0], v[1], v[2]};
}
[[nodiscard]] ASPERITY_HOT_INLINE StoredVector store(const Vec3& v) noexcept {
    return {v.x(), v.y(), v.z()};
}

[[nodiscard]] ASPERITY_HOT_INLINE double squared_magnitude(double x) noexcept {
    return x * x;
}
[[nodiscard]] ASPERITY_HOT_INLINE double squared_magnitude(const Vec3& x) noexcept {
    return x.squaredNorm();
}

/// The stored tangential vector `s` rotated into the plane normal to `n`, magnitude preserved:
/// when the contact normal turns, the spring turns with it instead of losing its normal part.
/// A spring exactly along n (a 90 degree turn in one step) has no tangential direction and is
/// dropped.
[[nodiscard]] ASPERITY_HOT_INLINE Vec3 rotate_into_tangent_plane(const Vec3& s,
                                                                 const Vec3& n) noexcept {
    const double along = s.dot(n);
    const Vec3 projected = s - along * n;
    const double stored_squared = s.squaredNorm();
    // The scale is 1/sqrt(1 - e), e = (s.n)^2 / |s|^2, tiny unless the normal turned far in one
    // step: then its series to e^4 is exact to round-off (the next term is below 1e-19 for
    // e < 2^-12), and costs one division instead of a division and a square root. (A spring of
    // zero length gives e = NaN and takes the exact branch.)
    const double e = along * along / stored_squared;
    if (e < 0x1p-12)
        return projected * (1.0 + e * (0.5 + e * (0.375 + e * (0.3125 + e * 0.2734375))));
    const double length_squared = projected.squaredNorm();
    if (length_squared == 0.0)
        return Vec3::Zero();
    return projected * std::sqrt(stored_squared / length_squared);
}

/// Coulomb limit mu F_n [N] (1.15); a contact in net tension (F_n < 0, possible with adhesion or
/// damping) carries no Coulomb friction.
[[nodiscard]] ASPERITY_HOT_INLINE double coulomb_limit(double friction_coefficient,
                                                       double normal_force) noexcept {
    return friction_coefficient * std::max(normal_force, 0.0);
}

/// One step of the spring. V is Vec3 (tangential displacement, rolling angle) or double
/// (twisting angle about n).
template <class V>
struct SpringStep {
    V force;                     ///< -k x - eta v, limited to `limit` (force or torque on i)
    V displacement;              ///< stored displacement after truncation (the new history)
    double elastic_energy = 0.0; ///< 1/2 k |x|^2 after truncation [J]
    double dissipated = 0.0;     ///< [J] this step: truncated spring energy or dashpot work
    bool at_limit = false;       ///< the force reached the limit (sliding / full mobilisation)
};

/// Advances the spring to `displacement` (already rotated into the current plane and advanced by
/// velocity * dt) and applies the limit:
///  - spring force |k x| > limit: sliding. The spring is truncated to |k x| = limit (Cundall and
///    Strack 1979) so that a reversal unloads elastically from the limit; the dashpot is inactive
///    while sliding (as in LIGGGHTS and Ai et al. 2011). Dissipated: the spring energy removed by
///    the truncation, 1/2 k (|x_trial|^2 - |x_new|^2) = limit * slip + 1/2 k slip^2, i.e. the
///    sliding work to first order in the step, and exactly what keeps the spring energy budget
///    closed.
///  - otherwise the dashpot adds -eta v; if that pushes |F| above the limit, F is scaled back to
///    the limit (Coulomb never exceeded) without touching the spring, which is still below its
///    limit. Dissipated: the work of the non-elastic part, -(F + k x) . v dt, which is >= 0.
/// A zero stiffness (Mindlin at a = 0) stores no force and is never truncated.
template <class V>
[[nodiscard]] ASPERITY_HOT_INLINE SpringStep<V>
coulomb_spring_step(const V& displacement, const V& velocity, double stiffness, double damping,
                    double limit, double dt) noexcept {
    SpringStep<V> r{-stiffness * displacement, displacement};
    const double stretched = squared_magnitude(displacement);
    // Compared squared: a sticking contact (the common case) needs no square root.
    if (stiffness * stiffness * stretched > limit * limit) {
        const double spring = stiffness * std::sqrt(stretched);
        r.displacement = displacement * (limit / spring);
        r.force = -stiffness * r.displacement;
        r.at_limit = true;
        r.elastic_energy = 0.5 * limit * limit / stiffness;
        r.dissipated = 0.5 * stiffness * stretched - r.elastic_energy;
        return r;
    }
    r.elastic_energy = 0.5 * stiffness * stretched;
    if (damping > 0.0) {
        r.force = r.force - damping * velocity;
        const double total_squared = squared_magnitude(r.force);
        if (total_squared > limit * limit) {
            r.force = r.force * (limit / std::sqrt(total_squared));
            r.at_limit = true;
        }
        const V viscous = r.force + stiffness * displacement;
        if constexpr (std::is_same_v<V, double>)
            r.dissipated = -viscous * velocity * dt;
        else
            r.dissipated = -viscous.dot(velocity) * dt;
    }
    return r;
}

/// The previous step's tangential displacement carried into this step's tangent plane and
/// advanced by the sliding velocity, s + v_s dt (1.13); v_s includes rotation.
[[nodiscard]] ASPERITY_HOT_INLINE Vec3 advanced_displacement(const StoredVector& s,
                                                             const ContactGeometry& g) noexcept {
    return rotate_into_tangent_plane(load(s), g.normal) + g.sliding_velocity * g.dt;
}

/// coulomb_spring_step for a tangential law: `advanced` from advanced_displacement; the new
/// history is written to `displacement`.
[[nodiscard]] ASPERITY_HOT_INLINE TangentialResult
limited_tangential_spring(const ContactGeometry& g, const Vec3& advanced, double stiffness,
                          double damping, double limit, StoredVector& displacement) noexcept {
    const auto step =
        coulomb_spring_step(advanced, g.sliding_velocity, stiffness, damping, limit, g.dt);
    displacement = store(step.displacement);
    return {step.force, step.elastic_energy, step.dissipated, step.at_limit};
}

} // namespace asperity::dem::detail
