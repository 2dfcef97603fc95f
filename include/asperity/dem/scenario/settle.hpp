#pragma once
// Settling a bed until it is at rest: the kinetic energy (translational + rotational) of the
// free particles below `ratio` of their potential energy sum_i m_i g (h_i - h_floor), with the
// height h measured along -gravity (the criterion every scenario of the seed's chapters 2 and 3
// starts from; the seed lets its beds settle before the drum turns, ch. 2 §IV).
//
// Free dynamics alone can take very long to reach 1e-6 (a bed of a few thousand frictional
// spheres creeps and rattles). The optional aid is a power quench, as in FIRE-type relaxation:
// at every failed check, each free particle moving against the force on it (F . v < 0, F the
// total force of the last evaluation, gravity included) is stopped, and each spinning against
// its torque (T . w < 0) stops spinning. A particle in free fall (F . v > 0) or pressed on by
// its contacts keeps its motion, so a falling bed is not slowed; a rebound or a rattle, moving
// uphill against its potential, loses its kinetic energy. Positions, forces and contact
// histories are kept. Convergence is only judged at a check after `check_every` steps of free
// dynamics since the last quench, so a settled result means the bed itself stayed below the
// criterion over a free relaxation. Works with any Simulation (any composed contact model, walls
// and boundary).
#include "asperity/core/error.hpp"
#include "asperity/core/vector.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <cstddef>
#include <limits>

namespace asperity::dem::scenario {

/// When a bed counts as settled, and how to get there.
struct SettleCriterion {
    /// Kinetic over potential energy [-] below which the bed is at rest, > 0.
    double ratio = 1e-6;
    /// Steps of free dynamics between checks, > 0.
    std::size_t check_every = 1000;
    /// Steps after which settle gives up (returns settled = false), >= check_every.
    std::size_t max_steps = 2'000'000;
    /// Power-quench (quench()) at every failed check that more steps follow.
    bool quench = true;
};

/// What settle reached.
struct SettleResult {
    bool settled = false;     ///< the criterion held at the last check
    double ratio = 0.0;       ///< kinetic / potential energy [-] at the last check
    std::size_t steps = 0;    ///< steps taken by this call
    std::size_t quenches = 0; ///< quenches applied (checks at which quench() ran)
};

/// Potential energy [J] of the free particles, sum_i m_i |g| (h_i - floor_height) with
/// h = x . (-g/|g|) [m]: the height along -gravity.
[[nodiscard]] inline double potential_energy(const ParticleStore& p, const Vec3& gravity,
                                             double floor_height) {
    const double g = gravity.norm();
    const Vec3 up = -gravity / g;
    double e = 0.0;
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
        if (p.is_free(i))
            e += p.mass(i) * g * (p.position(i).dot(up) - floor_height);
    return e;
}

/// Kinetic over potential energy of the free particles (potential_energy; the kinetic energy
/// is translational + rotational).
[[nodiscard]] inline double kinetic_to_potential(const ParticleStore& p, const Vec3& gravity,
                                                 double floor_height) {
    double kinetic = 0.0;
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
        if (p.is_free(i))
            kinetic += 0.5 * p.mass(i) * p.velocity(i).squaredNorm() +
                       0.5 * p.inertia(i) * p.angular_velocity(i).squaredNorm();
    return kinetic / potential_energy(p, gravity, floor_height);
}

/// Stops every free particle that moves against its force (F . v < 0) and the spin of every
/// one that spins against its torque (T . w < 0), with the forces and torques of the last
/// evaluation in the store.
inline void quench(ParticleStore& p) {
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
        if (p.is_free(i)) {
            if (p.force(i).dot(p.velocity(i)) < 0.0)
                p.velocity(i) = Vec3::Zero();
            if (p.torque(i).dot(p.angular_velocity(i)) < 0.0)
                p.angular_velocity(i) = Vec3::Zero();
        }
}

/// Ignores the progress of settle.
struct NoSettleProgress {
    void operator()(std::size_t /*steps*/, double /*ratio*/) const noexcept {}
};

/// Steps `sim` until kinetic_to_potential(sim.particles(), gravity, floor_height) < c.ratio at
/// a check (every c.check_every steps), or c.max_steps steps are done; with c.quench, a failed
/// check that more steps follow quenches the bed. `gravity` [m/s^2] is
/// the simulation's (nonzero), `floor_height` [m] the floor's height along -gravity (every free
/// particle's centre must lie above it). `progress(steps, ratio)` is called at every check. Throws
/// InvalidParameter for bad settings or a bed with no potential energy above the floor.
template <class Sim, class Progress = NoSettleProgress>
SettleResult settle(Sim& sim, const Vec3& gravity, double floor_height, const SettleCriterion& c,
                    Progress&& progress = {}) {
    using namespace asperity::check;
    positive("settle ratio", c.ratio);
    positive("settle check_every", static_cast<double>(c.check_every), "steps");
    at_least("settle max_steps", static_cast<double>(c.max_steps),
             static_cast<double>(c.check_every), "check_every");
    positive("settle gravity |g|", gravity.norm(), "m/s^2");
    finite("settle floor_height", floor_height);
    const double potential = potential_energy(sim.particles(), gravity, floor_height);
    if (!(potential > 0.0))
        throw InvalidParameter("settle potential energy above the floor", potential,
                               "(0, inf) J: free particles above floor_height");
    SettleResult r;
    r.ratio = std::numeric_limits<double>::infinity();
    while (r.steps + c.check_every <= c.max_steps) {
        sim.run(c.check_every);
        r.steps += c.check_every;
        r.ratio = kinetic_to_potential(sim.particles(), gravity, floor_height);
        progress(r.steps, r.ratio);
        if (r.ratio < c.ratio) {
            r.settled = true;
            return r;
        }
        if (c.quench && r.steps + c.check_every <= c.max_steps) {
            quench(sim.particles());
            ++r.quenches;
        }
    }
    return r;
}

} // namespace asperity::dem::scenario
