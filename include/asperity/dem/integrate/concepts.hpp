#pragma once
// The integrator role of a Simulation. A step is
//   advance_positions(p, dt)  -> walls move, forces are computed at t + force_time_fraction dt
//   advance_velocities(p, dt)
// Both act on free owned particles only (fixed particles never move; prescribed ones are moved
// by their wall group). Forces and torques in the store are those of the last evaluation.
// Optional, detected by the Simulation: both take the particle parts of its threads
// (detail::Parts), and then a hook run on each part's thread after its particles
// (detail::NoPartHook's signature), e.g. VelocityVerlet.
#include "asperity/dem/particles/particle_store.hpp"

#include <concepts>

namespace asperity::dem {

template <class I>
concept Integrator = std::default_initializable<I> &&
    requires(const I& c, ParticleStore& p, double dt) {
    c.advance_positions(p, dt);
    c.advance_velocities(p, dt);
    /// Forces are evaluated at time t + force_time_fraction * dt of the step [0, 1].
    { I::force_time_fraction } -> std::convertible_to<double>;
};

/// Whether an integrator also advances the orientation quaternions (needed for output of
/// orientations and, later, clumps; costs about a sixth of a monodisperse step).
enum class OrientationUpdate { integrate, none };

} // namespace asperity::dem
