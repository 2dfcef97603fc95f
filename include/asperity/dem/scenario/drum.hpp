#pragma once
// The seed's rotating quasi-2D drum (ch. 2 §IV, ch. 3 §II.B): a ring of wall particles
// (drum_ring.hpp) rotating rigidly about its axis (WallGroupRotation), periodic along the axis,
// filled with free particles that are settled at rest (settle.hpp) before the drum turns.
// Usable with any composed contact model: the caller gives the type-pair table (type 0 free
// particles, type 1 the wall particles) and the SimulationConfig (gravity must be -g z).
//
//   const DrumSetup s{...};                               // validate(s) throws on bad input
//   std::mt19937_64 random(seed);
//   auto filled = fill_drum<Model>(s, table, config, criterion, random);  // pour and settle
//   DrumSimulation<Model> drum = make_drum<Model>(std::move(filled.particles), s, table,
//                                                 config, angular_speed(s.rpm));
//   drum.run(...); observe::angle_of_repose(drum.particles(), grid(s));
//
// Frame as drum_ring.hpp: axis +y, cross-section x-z centred on 0, gravity -z; the drum turns
// by +omega about +y. The Froude number is Fr = R omega^2 / g with R = D / 2 (ch. 2 §IV).
#include "asperity/core/error.hpp"
#include "asperity/dem/boundary/periodic.hpp"
#include "asperity/dem/insert/cylinder_region.hpp"
#include "asperity/dem/insert/random_sequential.hpp"
#include "asperity/dem/insert/uniform_diameter.hpp"
#include "asperity/dem/integrate/velocity_verlet.hpp"
#include "asperity/dem/neighbour/verlet_list.hpp"
#include "asperity/dem/observe/angle_of_repose.hpp"
#include "asperity/dem/scenario/drum_ring.hpp"
#include "asperity/dem/scenario/settle.hpp"
#include "asperity/dem/simulation/simulation.hpp"
#include "asperity/dem/wall/wall_group.hpp"
#include "asperity/dem/wall/wall_group_rotation.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <string>

namespace asperity::dem::scenario {

/// A drum and its fill. Lengths in metres.
struct DrumSetup {
    double inner_diameter = 0.06;      ///< D [m], the touching diameter (drum_ring.hpp)
    double depth = 3.6e-3;             ///< periodic length along the axis [m]
    double wall_diameter = 1.5e-3;     ///< d_w [m]
    double particle_diameter = 1.2e-3; ///< mean free-particle diameter d [m]
    double polydispersity = 0.05;      ///< diameters uniform in d (1 +- this) [-], [0, 1)
    double density = 7900.0;           ///< rho [kg/m^3] of free and wall particles
    double rpm = 10.0;                 ///< rotation rate [1/min], > 0
    double gravity = 9.81;             ///< g [m/s^2], > 0, along -z
    std::size_t particles = 3400;      ///< free particles inserted (fill == 0)
    /// Fill by level [-], (0, 1), or 0 for by count: insert `particles`, settle, delete every
    /// free particle whose centre lies above fill D from the drum's bottom, settle again.
    double fill = 0.0;
};

/// omega [rad/s] of a rotation rate [1/min].
[[nodiscard]] inline double angular_speed(double rpm) {
    return rpm * 2.0 * std::numbers::pi / 60.0;
}

/// Fr = R omega^2 / g, R = D / 2 (ch. 2 §IV).
[[nodiscard]] inline double froude(const DrumSetup& s) {
    const double w = angular_speed(s.rpm);
    return 0.5 * s.inner_diameter * w * w / s.gravity;
}

/// Throws InvalidParameter (parameter, value, valid range) for non-positive sizes, a drum too
/// small for its particles (D below 4 largest free diameters or 2 d_w), rpm <= 0, a
/// fill outside (0, 1), a depth below one free diameter or more particles than a solid
/// fraction 0.5 of the whole drum (fill_drum refuses what pouring cannot place).
inline void validate(const DrumSetup& s) {
    using namespace asperity::check;
    positive("particle_diameter", s.particle_diameter, "m");
    in_range("polydispersity", s.polydispersity, 0.0, 1.0, true);
    positive("wall_diameter", s.wall_diameter, "m");
    positive("density", s.density, "kg/m^3");
    positive("rpm", s.rpm, "1/min");
    positive("gravity", s.gravity, "m/s^2");
    const double d_max = s.particle_diameter * (1.0 + s.polydispersity);
    at_least("depth", s.depth, d_max, "largest particle diameter");
    at_least("inner_diameter", s.inner_diameter, std::max(4.0 * d_max, 2.0 * s.wall_diameter),
             "max(4 largest particle diameters, 2 wall_diameter)");
    if (s.fill != 0.0)
        in_range("fill", s.fill, 1e-9, 1.0, true);
    if (s.particles == 0)
        throw InvalidParameter("particles", 0.0, "[1, inf)");
    const double d = s.particle_diameter;
    const double r_in = 0.5 * s.inner_diameter - 0.5 * d_max;
    const double room =
        0.5 * std::numbers::pi * r_in * r_in * s.depth / (std::numbers::pi / 6.0 * d * d * d);
    if (static_cast<double>(s.particles) > room)
        throw InvalidParameter(
            "particles", static_cast<double>(s.particles),
            "[1, " + std::to_string(static_cast<std::size_t>(room)) +
                "] (solid fraction 0.5 of the whole drum; random insertion reaches less)");
}

/// The ring geometry of a setup.
[[nodiscard]] inline DrumRingGeometry ring_geometry(const DrumSetup& s) {
    return {s.inner_diameter, s.wall_diameter, s.depth};
}

/// The free-surface grid of a setup: columns of 2 d, bins of d / 2 (angle_of_repose.hpp).
[[nodiscard]] inline observe::FreeSurfaceGrid surface_grid(const DrumSetup& s) {
    observe::FreeSurfaceGrid g;
    g.drum_radius = 0.5 * s.inner_diameter;
    g.depth = s.depth;
    g.column_width = 2.0 * s.particle_diameter;
    g.bin_height = 0.5 * s.particle_diameter;
    return g;
}

template <class Model>
using DrumSimulation = Simulation<Model, VerletList, VelocityVerlet<>, Periodic<Axis::y>,
                                  WallGroup<WallGroupRotation>>;

/// The ring's wall particles (type 1, prescribed, group 0, density s.density).
[[nodiscard]] inline ParticleStore drum_ring_particles(const DrumSetup& s) {
    validate(s);
    ParticleStore p;
    for (const auto& w : drum_ring_sites(ring_geometry(s), 1)) {
        ParticleSpec spec;
        spec.radius = w.radius;
        spec.density = s.density;
        spec.type = 1;
        spec.position = w.position;
        spec.motion = Motion::prescribed;
        spec.group = 0;
        p.add(spec);
    }
    return p;
}

/// Adds up to `count` free particles (type 0, at rest, diameters uniform in
/// d (1 +- polydispersity)) by random sequential insertion into the free space of the drum,
/// clear of every particle of `p`; returns how many were placed.
inline std::size_t insert_free_particles(ParticleStore& p, const DrumSetup& s, std::size_t count,
                                         std::mt19937_64& random) {
    std::vector<insert::Sphere> existing;
    existing.reserve(p.owned_count());
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
        if (p.is_free(i))
            existing.push_back({p.position(i), p.radius(i), 0});
    const double d = s.particle_diameter;
    insert::InsertionOptions options;
    options.period = Vec3(0, s.depth, 0);
    options.max_attempts = 20000;
    const auto placed = insert::try_random_sequential(
        insert::CylinderRegion(Vec3::Zero(), Vec3::UnitY(), 0.5 * s.inner_diameter, s.depth),
        insert::UniformDiameter(d * (1 - s.polydispersity), d * (1 + s.polydispersity)), count,
        existing, random, options);
    for (const auto& f : placed) {
        ParticleSpec spec;
        spec.radius = f.radius;
        spec.density = s.density;
        spec.position = f.position;
        p.add(spec);
    }
    return placed.size();
}

/// The drum of `particles` turning at `omega` [rad/s] (0 while settling).
template <class Model>
[[nodiscard]] DrumSimulation<Model> make_drum(ParticleStore particles, const DrumSetup& s,
                                              const TypePairTable<typename Model::params>& table,
                                              const SimulationConfig& config, double omega) {
    const double box = s.inner_diameter + 4.0 * s.wall_diameter;
    const double skin = 0.1 * s.particle_diameter;
    return DrumSimulation<Model>(
        std::move(particles), table, config,
        Periodic<Axis::y>(Vec3(-box, 0, -box), Vec3(box, s.depth, box)), VerletList(skin),
        WallGroup(0, WallGroupRotation(Vec3::Zero(), Vec3::UnitY(), omega)));
}

/// A settled fill: the particles and what each settling reached.
struct DrumFill {
    ParticleStore particles;
    SettleResult first;                 ///< after insertion
    std::optional<SettleResult> second; ///< after the deletion above the fill level
    std::size_t removed = 0;            ///< free particles deleted above the level
    std::size_t pour_steps = 0;         ///< steps of falling between insertion batches
};

/// Pours s.particles free particles into the drum at rest (insert_free_particles, in batches
/// while the earlier ones fall), settles, and with s.fill deletes the free
/// particles above the level and settles again. The floor of the potential energy is the
/// drum's bottom, z = -D / 2.
template <class Model, class Progress = NoSettleProgress>
[[nodiscard]] DrumFill fill_drum(const DrumSetup& s,
                                 const TypePairTable<typename Model::params>& table,
                                 const SimulationConfig& config, const SettleCriterion& c,
                                 std::mt19937_64& random, Progress&& progress = {}) {
    const Vec3 g(0, 0, -s.gravity);
    const double floor = -0.5 * s.inner_diameter;
    ParticleStore start = drum_ring_particles(s);
    std::size_t placed = insert_free_particles(start, s, s.particles, random);
    DrumSimulation<Model> sim = make_drum<Model>(std::move(start), s, table, config, 0.0);
    DrumFill f;
    // Pour in batches: what random insertion cannot place into the empty drum is inserted into
    // the space freed once the placed particles have fallen for sqrt(2 D / g).
    const auto fall_steps = static_cast<std::size_t>(
        std::ceil(std::sqrt(2.0 * s.inner_diameter / s.gravity) / config.time_step));
    while (placed < s.particles) {
        sim.run(fall_steps);
        f.pour_steps += fall_steps;
        const std::size_t more =
            insert_free_particles(sim.particles(), s, s.particles - placed, random);
        if (more == 0)
            throw InvalidParameter("particles", static_cast<double>(s.particles),
                                   "[1, " + std::to_string(placed) +
                                       "] (no more fitted into the drum after pouring)");
        placed += more;
    }
    f.first = settle(sim, g, floor, c, progress);
    if (s.fill > 0.0) {
        const double level = floor + s.fill * s.inner_diameter;
        ParticleStore& p = sim.particles();
        f.removed = p.remove_if(
            [&](ParticleStore::Index i) { return p.is_free(i) && p.position(i).z() > level; });
        f.second = settle(sim, g, floor, c, progress);
    }
    // a fresh store (ids 0..N-1 in index order) of the settled particles
    const ParticleStore& p = sim.particles();
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i) {
        ParticleSpec spec;
        spec.radius = p.radius(i);
        spec.mass = p.mass(i);
        spec.inertia = p.inertia(i);
        spec.type = p.type(i);
        spec.position = p.position(i);
        spec.velocity = p.velocity(i);
        spec.angular_velocity = p.angular_velocity(i);
        spec.orientation = p.orientation(i);
        spec.motion = p.is_free(i) ? Motion::free : Motion::prescribed;
        spec.group = p.is_free(i) ? no_group : 0;
        f.particles.add(spec);
    }
    return f;
}

} // namespace asperity::dem::scenario
