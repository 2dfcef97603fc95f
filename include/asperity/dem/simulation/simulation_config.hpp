#pragma once
// Run-time settings of a Simulation (everything that is not a policy type).
#include "asperity/core/vector.hpp"
#include "asperity/dem/simulation/time_step_check.hpp"

#include <cstddef>
#include <iostream>

namespace asperity::dem {

/// What happens to a free particle that leaves the box on an axis that is not periodic.
enum class LostParticles {
    stop,  ///< the run stops (SimulationUnstable naming the particle and its position)
    remove ///< it is removed from the store and counted (Simulation::lost_count())
};

struct SimulationConfig {
    double time_step = 0.0;        ///< dt [s], > 0
    Vec3 gravity = Vec3::Zero();   ///< g [m/s^2], acts on free particles (and free-axis walls)
    TimeStepCheck time_step_check; ///< reference step and fractions (required unless overridden)
    /// Instability guard: an overlap alpha > max_overlap_fraction min(R_i, R_j) stops the run
    /// (InvalidParameter at the start, SimulationUnstable during a step). In (0, 1].
    double max_overlap_fraction = 0.25;
    /// A start (construction, or the first step after particles were added or removed) with an
    /// overlap alpha > warn_overlap_fraction min(R_i, R_j) is reported to `warnings`, naming
    /// the pair and its position. In [0, max_overlap_fraction].
    double warn_overlap_fraction = 0.05;
    /// Free particles must stay in the boundary's box on the axes that are not periodic, where
    /// it has one (hi > lo; an Open boundary made without a box has none): a particle found
    /// outside at a neighbour rebuild stops the run or is removed (lost_particles). A start
    /// with a particle outside is refused either way (InvalidParameter).
    LostParticles lost_particles = LostParticles::stop;
    /// Force-loop blocks (threads with OpenMP). Results are bit-for-bit reproducible for a
    /// fixed value, with or without OpenMP; changing it changes the summation order of the
    /// force on a particle and so the last bits (docs/engine-core.md).
    std::size_t threads = 1;
    /// Re-sort the particles layer by layer (layer_order) at every sort_interval-th neighbour
    /// rebuild (1 = every rebuild, 0 = never). The first build is always sorted unless 0.
    std::size_t sort_interval = 20;
    /// The re-sort cuts a layer into bands of at most about this many particles (> 0;
    /// layer_strips): a larger layer's partners no longer fit the L2 cache.
    std::size_t layer_particles = 2048;
    /// Sum the pair contacts' energy terms into step_energy() at every step (the energy budget
    /// needs it). false saves a few per cent of the pair loop; step_energy() then holds the
    /// analytic walls' terms only (refresh_forces() always sums everything).
    bool track_energy = true;
    std::ostream* warnings = &std::clog; ///< where warnings go (nullptr = nowhere)
};

} // namespace asperity::dem
