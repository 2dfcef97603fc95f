#pragma once
// Sheared parallel plates (ch. 3 §II.B, Fig 3.2; the granular viscosity of ch. 3 §VI): two
// plates of wall particles, each wall_length x wall_width wall-particle diameters (20 x 4 of
// 1.5 mm in the seed), periodic along x and y, with free particles between them (800 of
// 1.2 mm +-5 % in the seed, density 7900 kg/m^3 for both). The bottom plate slides at a set
// velocity (0: fixed); the top plate slides along x (12 cm/s in the seed) and is free along z
// under its weight and an optional normal load, so the sheared bed can dilate.
//
//   std::mt19937_64 random(seed);
//   auto [store, cell] = shear_plates_layout(ShearPlatesGeometry{}, random);
//   auto sim = make_shear_plates<Model>(std::move(store), cell, table, config, skin);
//   settle(sim, config.gravity, cell.bottom_surface, SettleCriterion{});   // settle.hpp
//   start_shear(sim, 0.12);
//   per step: shear_stress(sim, cell); top_surface(sim, cell) (dilatancy)
//
// Types: the free particles are type 0, the wall particles type 1 (the parameter table has
// two rows; the seed sets the wall-free friction to 0.5 whatever the free-free one). Groups:
// the bottom plate is wall group 0 (Sliding), the top plate group 1 (SlidingFreeAxis).
// Both plates are one layer of touching wall particles on a square grid in the plane z =
// const: bottom centres at z = d_w / 2, so its surface (the tops of its particles) is at
// z = d_w. The free particles are inserted at random (insert/random_sequential.hpp) into a
// loose column of solid fraction fill_fraction above the bottom plate; the top plate starts
// just above the column and falls onto the bed while it settles.
#include "asperity/core/error.hpp"
#include "asperity/dem/boundary/periodic.hpp"
#include "asperity/dem/insert/box_region.hpp"
#include "asperity/dem/insert/random_sequential.hpp"
#include "asperity/dem/insert/uniform_diameter.hpp"
#include "asperity/dem/integrate/velocity_verlet.hpp"
#include "asperity/dem/neighbour/verlet_list.hpp"
#include "asperity/dem/observe/velocity_profile.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/scenario/shear_plates_motion.hpp"
#include "asperity/dem/simulation/simulation.hpp"
#include "asperity/dem/wall/wall_group.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <utility>

namespace asperity::dem::scenario {

/// Geometry and material of the cell (the seed's values by default).
struct ShearPlatesGeometry {
    double wall_diameter = 1.5e-3;     ///< d_w [m] of the wall particles, > 0
    std::size_t wall_length = 20;      ///< wall particles along x (flow): L_x = wall_length d_w
    std::size_t wall_width = 4;        ///< wall particles along y: L_y = wall_width d_w
    std::size_t particles = 800;       ///< free particles, >= 1
    double particle_diameter = 1.2e-3; ///< mean free-particle diameter d [m], > 0
    /// Free diameters uniform in [d (1 - p), d (1 + p)] (number-weighted), p in [0, 0.5).
    double polydispersity = 0.05;
    double density = 7900.0; ///< [kg/m^3] of free and wall particles, > 0
    /// Solid fraction of the loose column the free particles are inserted into, (0, 0.45].
    double fill_fraction = 0.25;
};

/// Throws InvalidParameter (parameter, value, valid range) for a cell that cannot work: sizes
/// not positive, a periodic side shorter than two of the largest free particles (a particle
/// would touch its own image), free particles small enough to fall through the square grid of
/// a plate (d_min <= (sqrt 2 - 1) d_w), no particles, a fill fraction outside (0, 0.45].
inline void validate(const ShearPlatesGeometry& g) {
    check::positive("wall_diameter", g.wall_diameter, "m");
    check::positive("particle_diameter", g.particle_diameter, "m");
    check::in_range("polydispersity", g.polydispersity, 0.0, 0.5, true);
    check::positive("density", g.density, "kg/m^3");
    check::in_range("fill_fraction", g.fill_fraction, 1e-3, 0.45);
    check::at_least("particles", static_cast<double>(g.particles), 1.0, "1");
    const double d_max = g.particle_diameter * (1.0 + g.polydispersity);
    const double d_min = g.particle_diameter * (1.0 - g.polydispersity);
    const double least = std::ceil(2.0 * d_max / g.wall_diameter);
    check::at_least("wall_length", static_cast<double>(g.wall_length), least,
                    "2 d_max / d_w (two of the largest free particles)");
    check::at_least("wall_width", static_cast<double>(g.wall_width), least,
                    "2 d_max / d_w (two of the largest free particles)");
    const double hole = (std::numbers::sqrt2 - 1.0) * g.wall_diameter;
    if (!(d_min > hole))
        throw InvalidParameter("smallest free-particle diameter d (1 - polydispersity)", d_min,
                               "(" + std::to_string(hole) +
                                   ", inf) m: larger than the hole of the plates' square grid, "
                                   "(sqrt 2 - 1) wall_diameter");
}

/// Where the cell's parts are.
struct ShearPlatesCell {
    Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); ///< periodic box [m]; x, y periodic
    double area = 0.0;                         ///< L_x L_y [m^2]
    double bottom_surface = 0.0; ///< z [m] of the bottom plate's surface (its particles' tops)
    double top_surface = 0.0;    ///< z [m] of the top plate's surface (bottoms) at the start
    static constexpr std::int32_t bottom_group = 0, top_group = 1;
    static constexpr std::uint32_t particle_type = 0, wall_type = 1;
};

/// The particles of the cell (wall particles first: bottom plate, then top plate, each row by
/// row along x; then the free particles) and its layout. Draws the free particles' sizes and
/// positions from `random`.
[[nodiscard]] inline std::pair<ParticleStore, ShearPlatesCell>
shear_plates_layout(const ShearPlatesGeometry& g, std::mt19937_64& random) {
    validate(g);
    const double dw = g.wall_diameter, rw = 0.5 * dw;
    const double lx = static_cast<double>(g.wall_length) * dw;
    const double ly = static_cast<double>(g.wall_width) * dw;
    const double d_lo = g.particle_diameter * (1.0 - g.polydispersity);
    const double d_hi = g.particle_diameter * (1.0 + g.polydispersity);
    // <d^3> of a diameter uniform in [a, b]: (b^4 - a^4) / (4 (b - a)).
    const double mean_cube = d_hi > d_lo
                                 ? (std::pow(d_hi, 4) - std::pow(d_lo, 4)) / (4.0 * (d_hi - d_lo))
                                 : std::pow(d_lo, 3);
    const double volume = static_cast<double>(g.particles) * std::numbers::pi / 6.0 * mean_cube;
    const double column = volume / (g.fill_fraction * lx * ly) + d_hi;
    ShearPlatesCell cell;
    cell.area = lx * ly;
    cell.bottom_surface = dw;
    cell.top_surface = dw + column;
    const double top_centre = cell.top_surface + rw;
    cell.lo = Vec3::Zero();
    cell.hi = Vec3(lx, ly, top_centre + rw);

    ParticleStore store;
    store.reserve(2 * g.wall_length * g.wall_width + g.particles);
    const auto plate = [&](double z, std::int32_t group) {
        for (std::size_t j = 0; j < g.wall_width; ++j)
            for (std::size_t i = 0; i < g.wall_length; ++i) {
                ParticleSpec s;
                s.radius = rw;
                s.density = g.density;
                s.type = ShearPlatesCell::wall_type;
                s.position = Vec3((static_cast<double>(i) + 0.5) * dw,
                                  (static_cast<double>(j) + 0.5) * dw, z);
                s.motion = Motion::prescribed;
                s.group = group;
                store.add(s);
            }
    };
    plate(rw, ShearPlatesCell::bottom_group);
    plate(top_centre, ShearPlatesCell::top_group);

    insert::InsertionOptions options;
    options.period = Vec3(lx, ly, 0.0);
    const auto spheres = insert::random_sequential(
        insert::BoxRegion(Vec3(0.0, 0.0, cell.bottom_surface), Vec3(lx, ly, cell.top_surface)),
        insert::UniformDiameter(d_lo, d_hi, static_cast<int>(ShearPlatesCell::particle_type)),
        g.particles, {}, random, options);
    for (const auto& sphere : spheres) {
        ParticleSpec s;
        s.radius = sphere.radius;
        s.density = g.density;
        s.type = ShearPlatesCell::particle_type;
        s.position = sphere.position;
        store.add(s);
    }
    return {std::move(store), cell};
}

template <class Model>
using ShearPlatesSimulation =
    Simulation<Model, VerletList, VelocityVerlet<>, Periodic<Axis::x, Axis::y>, WallGroup<Sliding>,
               WallGroup<SlidingFreeAxis>>;

/// The cell's simulation, plates at rest (start_shear sets them sliding). table: two types
/// (ShearPlatesCell::particle_type, wall_type); skin [m] of the Verlet list, >= 0;
/// normal_load [N], >= 0: pushes the top plate down besides its weight (the seed: 0).
template <class Model>
[[nodiscard]] ShearPlatesSimulation<Model>
make_shear_plates(ParticleStore particles, const ShearPlatesCell& cell,
                  TypePairTable<typename Model::params> table, const SimulationConfig& config,
                  double skin, double normal_load = 0.0) {
    check::non_negative("skin", skin, "m");
    check::non_negative("normal_load", normal_load, "N");
    return ShearPlatesSimulation<Model>(
        std::move(particles), std::move(table), config,
        Periodic<Axis::x, Axis::y>(cell.lo, cell.hi), VerletList(skin),
        WallGroup<Sliding>(ShearPlatesCell::bottom_group, Sliding()),
        WallGroup<SlidingFreeAxis>(ShearPlatesCell::top_group,
                                   SlidingFreeAxis(Vec3::UnitZ(), -normal_load)));
}

/// Sets the plates sliding along x from now on: top_speed and bottom_speed [m/s], finite,
/// top_speed != bottom_speed.
template <class Model>
void start_shear(ShearPlatesSimulation<Model>& sim, double top_speed, double bottom_speed = 0.0) {
    check::finite("top_speed", top_speed);
    check::finite("bottom_speed", bottom_speed);
    if (top_speed == bottom_speed)
        throw InvalidParameter("top_speed - bottom_speed", 0.0, "non-zero m/s (a shear)");
    sim.template wall<0>().motion().set_velocity(Vec3(bottom_speed, 0.0, 0.0));
    sim.template wall<1>().motion().set_velocity(Vec3(top_speed, 0.0, 0.0));
}

/// Shear stress on the top plate [Pa] at the last force evaluation: -F_x / (L_x L_y).
template <class Model>
[[nodiscard]] double shear_stress(const ShearPlatesSimulation<Model>& sim,
                                  const ShearPlatesCell& cell) {
    return observe::plate_shear_stress(sim.wall_load(1).force, cell.area);
}

/// Height of the top plate's surface [m] now (it moves along z).
template <class Model>
[[nodiscard]] double top_surface(const ShearPlatesSimulation<Model>& sim,
                                 const ShearPlatesCell& cell) {
    return cell.top_surface + sim.template wall<1>().motion().normal().position();
}

/// Relative displacement of the plates along x [m] since the start.
template <class Model>
[[nodiscard]] double plate_displacement(const ShearPlatesSimulation<Model>& sim) {
    return sim.template wall<1>().motion().sliding().displacement().x() -
           sim.template wall<0>().motion().displacement().x();
}

} // namespace asperity::dem::scenario
