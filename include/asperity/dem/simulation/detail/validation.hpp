#pragma once
// The checks a Simulation makes when it is built (settings, types, interaction ranges, the
// periodic box, the time step) and the text of its instability errors.
#include "asperity/core/error.hpp"
#include "asperity/core/parallel.hpp"
#include "asperity/core/type_pair_table.hpp"
#include "asperity/dem/neighbour/pair_cutoff.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/simulation/detail/force_pass.hpp"
#include "asperity/dem/simulation/simulation_config.hpp"

#include <algorithm>
#include <cstdint>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace asperity::dem::detail {

inline void validate_config(const SimulationConfig& config, const ParticleStore& particles) {
    check::positive("time_step", config.time_step, "s");
    check::in_range("max_overlap_fraction", config.max_overlap_fraction, 0.0, 1.0);
    if (!(config.max_overlap_fraction > 0.0))
        throw InvalidParameter("max_overlap_fraction", config.max_overlap_fraction, "(0, 1]");
    check::in_range("warn_overlap_fraction", config.warn_overlap_fraction, 0.0,
                    config.max_overlap_fraction);
    if (config.threads < 1)
        throw InvalidParameter("threads", 0.0, "[1, inf)");
    if (config.threads > 1 && !parallel::has_openmp && config.warnings != nullptr)
        *config.warnings
            << "asperity: warning: threads = " << config.threads
            << " but this program was built without OpenMP: the force loop runs on "
               "one thread (asperity::asperity brings OpenMP unless ASPERITY_OPENMP=OFF)\n";
    if (config.layer_particles < 1)
        throw InvalidParameter("layer_particles", 0.0, "[1, inf)");
    for (int a = 0; a < 3; ++a)
        check::finite("gravity", config.gravity[a]);
    if (particles.empty())
        throw InvalidParameter("particle count", 0.0, "[1, inf)");
}

// The neighbour cut-off of every type pair that meets: particle types present with each other
// and with the analytic walls' types (mark_wall_types(wall_type) sets their entries, one per
// type). Every particle type must be in the pair table, and every periodic box length at least
// twice the largest cut-off.
template <class Model, class Boundary, class MarkWallTypes>
[[nodiscard]] PairCutoff
pair_cutoff(const ParticleStore& particles, const TypePairTable<typename Model::params>& params,
            const MarkWallTypes& mark_wall_types, double skin, const Boundary& boundary) {
    const std::size_t types = params.type_count();
    std::vector<char> present(types, 0);
    double max_radius = 0.0;
    for (ParticleStore::Index i = 0; i < particles.owned_count(); ++i) {
        if (particles.type(i) >= types)
            throw InvalidParameter("type of particle id " + std::to_string(particles.id(i)),
                                   particles.type(i),
                                   "[0, " + std::to_string(types - 1) + "] (pair table)");
        present[particles.type(i)] = 1;
        max_radius = std::max(max_radius, particles.radius(i));
    }
    std::vector<char> wall_type(types, 0);
    mark_wall_types(wall_type);
    TypePairTable<double> range(types);
    for (std::size_t a = 0; a < types; ++a)
        for (std::size_t b = a; b < types; ++b) {
            const bool needed =
                (present[a] && (present[b] || wall_type[b])) || (present[b] && wall_type[a]);
            double r = 0.0;
            if (needed)
                r = Model::interaction_range(params.at(a, b), max_radius);
            range.set(a, b, check::non_negative("interaction range", r, "m"));
        }
    PairCutoff cutoff(std::move(range), max_radius);
    const double reach = 2.0 * (2.0 * max_radius + cutoff.max_range() + skin);
    for (int a = 0; a < 3; ++a)
        if (boundary.is_periodic(a)) {
            const double length = boundary.hi()[a] - boundary.lo()[a];
            if (!(length >= reach))
                throw InvalidParameter(std::string("periodic box length ") + "xyz"[a], length,
                                       "[2 x largest neighbour cut-off = " + std::to_string(reach) +
                                           " m, inf)");
        }
    return cutoff;
}

inline void check_time_step(const SimulationConfig& config) {
    const TimeStepCheck& c = config.time_step_check;
    if (c.override_check)
        return;
    check::positive("time_step_check.reference (TimeStepCheck::rayleigh or hertz_*, or "
                    "override_check)",
                    c.reference, "s");
    check::positive("time_step_check.reject_fraction", c.reject_fraction);
    check::in_range("time_step_check.warn_fraction", c.warn_fraction, 0.0, c.reject_fraction);
    const double dt = config.time_step;
    if (dt > c.reject_fraction * c.reference) {
        std::ostringstream range;
        range.precision(6);
        range << "(0, " << c.reject_fraction << " x reference step " << c.reference
              << " s] (reduce dt, raise reject_fraction, or set override_check)";
        throw InvalidParameter("time_step", dt, range.str());
    }
    if (dt > c.warn_fraction * c.reference && config.warnings != nullptr)
        *config.warnings << "asperity: warning: time step " << dt << " s is " << dt / c.reference
                         << " of the reference step " << c.reference << " s (warning above "
                         << c.warn_fraction << ")\n";
}

// The permutation that puts the particles into a saved run's index order (ids, one per owned
// particle; `saved_positions` build positions saved with them, or none).
[[nodiscard]] inline std::vector<ParticleStore::Index>
saved_order(const ParticleStore& particles, std::span<const ParticleStore::Id> ids,
            std::size_t saved_positions) {
    const std::size_t n = particles.owned_count();
    if (ids.size() != n || (saved_positions != 0 && saved_positions != n))
        throw InvalidParameter("saved particle count", static_cast<double>(ids.size()),
                               "owned_count() = " + std::to_string(n));
    std::vector<ParticleStore::Index> order(n);
    for (std::size_t s = 0; s < n; ++s) {
        const auto i = particles.index_of(ids[s]);
        if (!i)
            throw InvalidParameter("saved particle id", static_cast<double>(ids[s]),
                                   "an id of this Simulation's particles");
        order[s] = *i;
    }
    return order;
}

[[nodiscard]] inline std::string overlap_description(const ParticleStore& particles,
                                                     const Worst& worst) {
    std::ostringstream why;
    why << "overlap / radius of particle id " << particles.id(worst.i);
    if (worst.wall >= 0)
        why << " and wall " << worst.wall;
    else
        why << " and particle id " << particles.id(worst.j);
    return why.str();
}

[[nodiscard]] inline std::string instability_message(const std::string& what,
                                                     const SimulationConfig& config,
                                                     std::uint64_t step, double time,
                                                     const Worst& worst) {
    std::ostringstream m;
    m.precision(10);
    m << "asperity: simulation unstable at step " << step << ", t = " << time << " s: " << what;
    if (worst.ratio > config.max_overlap_fraction)
        m << " = " << worst.ratio << " > max_overlap_fraction " << config.max_overlap_fraction;
    m << "; reduce the time step (dt = " << config.time_step
      << " s) or check stiffness and initial overlaps";
    return m.str();
}

} // namespace asperity::dem::detail
