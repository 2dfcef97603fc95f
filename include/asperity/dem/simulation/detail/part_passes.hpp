#pragma once
// The integrator's two passes of a step over the particle parts (the force blocks' rows), with
// the checks that ride along on each part's thread where the integrator takes a per-part hook
// (PartHookIntegrator): the neighbour structure's displacement check after the drift, where
// it checks particle ranges (RangeCheckingStructure), and the instability guard's sums after
// the second kick (detail/guards.hpp). Each saves a parallel region of its own per step, and each
// part's positions are read by the core that has just written them.
#include "asperity/core/parallel.hpp"
#include "asperity/dem/integrate/concepts.hpp"
#include "asperity/dem/neighbour/concepts.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/simulation/detail/guards.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace asperity::dem::detail {

template <class Integrator, class Neighbours, class Boundary>
class PartPasses {
public:
    // What the passes work on.
    struct On {
        const Integrator& integrator;
        ParticleStore& particles;
        const Neighbours& neighbours;
        const Boundary& boundary;
        parallel::Parts parts;
    };
    static constexpr bool checks_on_parts =
        RangeCheckingStructure<Neighbours, Boundary> && PartHookIntegrator<Integrator>;
    static constexpr bool kicks_on_parts = PartHookIntegrator<Integrator>;

    // The drift; returns whether the neighbours need a rebuild. Integrators that take particle
    // parts get them (element-wise loops: the result does not depend on it).
    [[nodiscard]] bool advance_positions(const On& on, double dt) {
        if constexpr (checks_on_parts) {
            start_drift(on);
            drift_parts(on, dt);
            return drifted_out(on);
        } else {
            if constexpr (PartAwareIntegrator<Integrator>)
                on.integrator.advance_positions(on.particles, dt, on.parts);
            else
                on.integrator.advance_positions(on.particles, dt);
            return needs_rebuild(on);
        }
    }
    // The three pieces of advance_positions where the displacement check rides along: before
    // the drift; the drift, over the parts (inside a parallel region: this thread's parts);
    // whether a particle drifted out of its skin (after all parts are done).
    void start_drift(const On& on) {
        // An outdated list's reference positions do not apply: a rebuild is due anyway.
        outdated_ = on.neighbours.outdated(on.particles);
        moved_.assign(on.parts.size() - 1, 0);
    }
    void drift_parts(const On& on, double dt) {
        on.integrator.advance_positions(
            on.particles, dt, on.parts, [&](std::size_t part, std::size_t begin, std::size_t end) {
                if (!outdated_)
                    moved_[part] =
                        on.neighbours.moved_beyond(on.particles, on.boundary, begin, end);
            });
    }
    [[nodiscard]] bool drifted_out(const On& on) const {
        return outdated_ || std::ranges::any_of(moved_, [](std::uint8_t moved) { return moved; }) ||
               on.neighbours.moved_beyond(on.particles, on.boundary, on.particles.owned_count(),
                                          on.particles.total_count()); // ghosts
    }
    // Structures that can split their check over the parts get them (the answer does not
    // depend on it).
    [[nodiscard]] static bool needs_rebuild(const On& on) {
        if constexpr (PartCheckingStructure<Neighbours, Boundary>)
            return on.neighbours.needs_rebuild(on.particles, on.boundary, on.parts);
        else
            return on.neighbours.needs_rebuild(on.particles, on.boundary);
    }

    // The second kick, and the instability guard's sums for sound(). Inside a parallel region
    // (the force pass), each thread advances its own parts.
    void advance_velocities(const On& on, double dt) {
        const auto sum_positions = [x = on.particles.positions(), v = on.particles.velocities(),
                                    w = on.particles.angular_velocities(),
                                    this](std::size_t part, std::size_t begin, std::size_t end) {
            PartSoundness sums;
            for (std::size_t i = begin; i < end; ++i)
                sums.add(x[i], v[i], w[i]);
            sums_[part] = sums;
        };
        if constexpr (kicks_on_parts) {
            on.integrator.advance_velocities(on.particles, dt, on.parts, sum_positions);
        } else {
            if constexpr (PartAwareIntegrator<Integrator>)
                on.integrator.advance_velocities(on.particles, dt, on.parts);
            else
                on.integrator.advance_velocities(on.particles, dt);
            parallel::for_each_part(on.parts, on.particles.owned_count(), sum_positions);
        }
    }
    // Whether every part's sum is finite (a non-finite force shows in the velocities, a
    // non-finite velocity in the positions one step later) and no |v|^2 exceeds
    // `fastest` [m^2/s^2]. The sums cost a few flops per particle, on data the kick has just
    // written; on the parts' own threads: read by another core, the positions would be fetched
    // back by the core that drifts them (one thread's drift took twice as long).
    [[nodiscard]] bool sound(double fastest) const {
        return std::ranges::all_of(sums_, [fastest](const PartSoundness& s) {
            return std::isfinite(s.sum) && s.fastest <= fastest;
        });
    }
    // After a new partition into `parts` parts.
    void repartition(std::size_t parts) { sums_.assign(parts, PartSoundness{}); }

private:
    std::vector<PartSoundness> sums_; // the instability guard's, one per part
    std::vector<std::uint8_t> moved_; // the displacement check's, one per part
    bool outdated_ = false;           // the displacement check's: a rebuild is due anyway
};

} // namespace asperity::dem::detail
