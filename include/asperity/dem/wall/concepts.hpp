#pragma once
// The wall roles a Simulation<..., Walls...> accepts; every wall in the pack is one "wall
// group" for the load measurement (Simulation::wall_load(k)).
//
// SurfaceWall: an analytic surface (plane, cylinder, triangle mesh) in contact with particles
//   through the same contact model, with R* = R_i and m* = m_i (sphere_wall). Its type() is a
//   row of the Simulation's type-pair table. It reports, for a particle centre x, every wall
//   point closer than `reach` (= R_i + the model's interaction range) with the wall's velocity
//   there; `key` tells apart several contacts of one particle with the same wall (a triangle
//   id; 0 for a plane) and keys the contact history.
// ParticleWall: a group of particles with prescribed motion (the seed's walls made of
//   particles): members are the particles whose group() equals the wall's group(); the wall
//   moves them rigidly each step and measures the load on them.
#include "asperity/core/vector.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/wall/wall_load.hpp"

#include <concepts>
#include <cstdint>

namespace asperity::dem {

/// One wall point in reach of a particle.
struct WallContactPoint {
    Vec3 point;            ///< [m] wall point nearest to the particle centre
    Vec3 velocity;         ///< [m/s] of the wall material at that point
    Vec3 angular_velocity; ///< [rad/s] of the wall body
    std::uint32_t key = 0; ///< which contact of this particle with this wall (0 for a plane)
};

namespace detail {
struct WallContactSink {
    void operator()(const WallContactPoint&) const noexcept {}
};
} // namespace detail

template <class W>
concept SurfaceWall = requires(const W& cw, W& w, const Vec3& x, double reach, double t,
                               detail::WallContactSink sink) {
    { cw.type() } -> std::convertible_to<std::uint32_t>;
    /// Calls sink(WallContactPoint) for each wall point nearer than reach [m] to x.
    cw.for_each_contact(x, reach, sink);
    /// Moves the wall to its prescribed pose at time t [s].
    w.move_to(t);
    /// Point [m] about which Simulation::wall_load reports the torque.
    { cw.torque_centre() } -> std::convertible_to<Vec3>;
};

/// A surface wall that bounds its own motion: over `duration` [s] no point of it comes closer
/// to a point fixed in space than approach_bound(duration) [m]. The Simulation then looks for
/// contacts only among the particles near it (made again at each neighbour rebuild and once
/// the wall may have come skin / 2 closer) instead of scanning every particle every step.
template <class W>
concept BoundedApproachWall = SurfaceWall<W> && requires(const W& w, double duration) {
    { w.approach_bound(duration) } -> std::convertible_to<double>;
};

template <class W>
concept ParticleWall = requires(const W& cw, W& w, ParticleStore& p, const ParticleStore& cp,
                                double t, double dt, const WallLoad& load, const Vec3& g) {
    { cw.group() } -> std::convertible_to<std::int32_t>;
    /// Finds the members (again after a re-sort); throws InvalidParameter when there are none.
    w.bind(cp);
    /// Moves the members rigidly to time t [s]; dt [s] is the time since the last move and
    /// `load` the last measured load (a wall free along an axis integrates it, with gravity g).
    w.move_to(p, t, dt, load, g);
    /// Load of the free particles on the members, from the forces and torques in the store.
    { cw.measure(cp) } -> std::same_as<WallLoad>;
    { cw.torque_centre() } -> std::convertible_to<Vec3>;
};

template <class W>
concept Wall = SurfaceWall<W> || ParticleWall<W>;

} // namespace asperity::dem
