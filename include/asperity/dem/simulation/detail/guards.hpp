#pragma once
// The physics guards of a Simulation beyond the overlap bound (docs/engine-core.md):
//  - lost particles: a free particle outside the box on an axis that is not periodic (where the
//    boundary has a box on that axis, hi > lo) stops the run or is removed and counted
//    (SimulationConfig::lost_particles), checked at every neighbour rebuild, where the positions
//    are wrapped anyway; between rebuilds a particle moves less than skin / 2;
//  - instability: the NaN guard's per-part sums (detail/part_passes.hpp) also hold |omega|^2 and
//    the largest |v|^2 of the part, so that a non-finite kinetic energy and a displacement per
//    step |v| dt above the neighbour skin stop the run; the particle is looked for only then;
//  - a warning for a start with an overlap above SimulationConfig::warn_overlap_fraction.
#include "asperity/core/error.hpp"
#include "asperity/core/vector.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/simulation/detail/force_pass.hpp"
#include "asperity/dem/simulation/detail/validation.hpp"
#include "asperity/dem/simulation/simulation_config.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>

namespace asperity::dem::detail {

inline void print_vector(std::ostream& out, const Vec3& v) {
    out << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
}

/// The part of a boundary's box that holds the free particles: [lo, hi] on every axis that is
/// not periodic and has hi > lo (an Open boundary made without a box has none).
class LostRegion {
public:
    LostRegion() = default;
    template <class Boundary>
    explicit LostRegion(const Boundary& boundary) : lo_(boundary.lo()), hi_(boundary.hi()) {
        for (int a = 0; a < 3; ++a)
            closed_[a] = !boundary.is_periodic(a) && hi_[a] > lo_[a];
        any_ = closed_[0] || closed_[1] || closed_[2];
    }
    /// Whether some axis has a box at all (else nothing is ever lost).
    [[nodiscard]] bool any() const noexcept { return any_; }
    /// The first axis on which x is outside, or -1.
    [[nodiscard]] int outside(const Vec3& x) const noexcept {
        for (int a = 0; a < 3; ++a)
            if (closed_[a] && !(x[a] >= lo_[a] && x[a] <= hi_[a]))
                return a;
        return -1;
    }
    /// Whether particle i is a free particle outside the region.
    [[nodiscard]] bool is_lost(const ParticleStore& p, ParticleStore::Index i) const {
        return p.is_free(i) && outside(p.position(i)) >= 0;
    }
    /// The free particle outside the region of lowest index, if any.
    [[nodiscard]] std::optional<ParticleStore::Index> first_lost(const ParticleStore& p) const {
        if (any_)
            for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
                if (is_lost(p, i))
                    return i;
        return std::nullopt;
    }
    /// Where particle i is and which face it passed.
    [[nodiscard]] std::string describe(const ParticleStore& p, ParticleStore::Index i) const {
        const Vec3& x = p.position(i);
        const int a = outside(x);
        std::ostringstream m;
        m.precision(10);
        m << "particle id " << p.id(i) << " at x = ";
        print_vector(m, x);
        m << " m is outside the box on axis "
          << "xyz"[a] << " (not periodic): [" << lo_[a] << ", " << hi_[a] << "] m";
        return m.str();
    }

    /// A start with a free particle outside is refused (InvalidParameter).
    void refuse_outside(const ParticleStore& p) const {
        if (const auto i = first_lost(p)) {
            const int a = outside(p.position(*i));
            std::ostringstream range;
            range << "[" << lo_[a] << ", " << hi_[a] << "] m (the box, not periodic on "
                  << "xyz"[a] << ")";
            throw InvalidParameter(std::string("start position ") + "xyz"[a] + " of particle id " +
                                       std::to_string(p.id(*i)),
                                   p.position(*i)[a], range.str());
        }
    }

    /// After a neighbour rebuild: the free particles outside stop the run (LostParticles::stop)
    /// or are removed and counted in removed() (remove; all of them lost stops it too).
    void handle_lost(ParticleStore& p, LostParticles policy, std::uint64_t step, double time) {
        const auto first = first_lost(p);
        if (!first)
            return;
        std::size_t outside_count = 0;
        if (policy == LostParticles::remove)
            for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
                outside_count += is_lost(p, i);
        if (policy == LostParticles::stop || outside_count == p.owned_count())
            throw lost_error(describe(p, *first), step, time);
        removed_ += p.remove_if([&](ParticleStore::Index i) { return is_lost(p, i); });
    }
    /// Free particles removed so far (LostParticles::remove).
    [[nodiscard]] std::uint64_t removed() const noexcept { return removed_; }

    /// The error of a particle that left the box during the run (LostParticles::stop).
    [[nodiscard]] static SimulationUnstable lost_error(const std::string& where, std::uint64_t step,
                                                       double time) {
        std::ostringstream m;
        m.precision(10);
        m << "asperity: lost particle at step " << step << ", t = " << time << " s: " << where
          << "; enlarge the box, close it with walls, or set SimulationConfig::lost_particles "
             "= LostParticles::remove to delete and count such particles";
        return SimulationUnstable(m.str());
    }

private:
    Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
    bool closed_[3] = {false, false, false};
    bool any_ = false;
    std::uint64_t removed_ = 0;
};

/// The per-part sum of the instability guard for particles [begin, end): positions, |omega|^2
/// and |v|^2 summed (not finite for a NaN or an overflowing kinetic energy), and the largest
/// |v|^2 (the displacement check).
struct PartSoundness {
    double sum = 0.0;
    double fastest = 0.0; // max |v|^2 [m^2/s^2]
    void add(const Vec3& x, const Vec3& v, const Vec3& w) noexcept {
        const double v2 = v.squaredNorm();
        sum += x.sum() + v2 + w.squaredNorm();
        fastest = v2 > fastest ? v2 : fastest;
    }
};

/// Why the instability guard fired: the first particle with a non-finite position, velocity or
/// kinetic energy, or one that moved more than `skin` [m] in the last step of `dt` [s] (skin 0:
/// not checked). None when no single particle shows it.
[[nodiscard]] inline std::optional<std::string> unsound_particle(const ParticleStore& p, double dt,
                                                                 double skin) {
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i) {
        const Vec3 &x = p.position(i), &v = p.velocity(i), &w = p.angular_velocity(i);
        const double kinetic =
            0.5 * p.mass(i) * v.squaredNorm() + 0.5 * p.inertia(i) * w.squaredNorm();
        const double step = v.norm() * dt;
        const char* what = !x.allFinite() || !v.allFinite() ? "non-finite position or velocity"
                           : !std::isfinite(kinetic)        ? "non-finite kinetic energy"
                           : skin > 0.0 && step > skin      ? "displacement per step"
                                                            : nullptr;
        if (what == nullptr)
            continue;
        std::ostringstream m;
        m.precision(10);
        m << what << " of particle id " << p.id(i) << " (index " << i << ")";
        if (what[0] == 'd')
            m << ": |v| dt = " << step << " m > neighbour skin " << skin << " m";
        m << "; x = ";
        print_vector(m, x);
        m << " m, v = ";
        print_vector(m, v);
        m << " m/s, omega = ";
        print_vector(m, w);
        m << " rad/s";
        return m.str();
    }
    return std::nullopt;
}

/// The instability guard after the second kick: `sound(fastest)` of the integrator passes
/// (detail/part_passes.hpp) with |v| dt within the skin; if not, the particle that shows it
/// stops the run (SimulationUnstable).
template <class Passes>
void check_sound(const Passes& passes, const ParticleStore& p, const SimulationConfig& config,
                 double skin, std::uint64_t step, double time, const Worst& worst) {
    const double reach =
        skin > 0.0 ? skin / config.time_step : std::numeric_limits<double>::infinity();
    if (passes.sound(reach * reach))
        return;
    if (const auto why = unsound_particle(p, config.time_step, skin))
        throw SimulationUnstable(instability_message(*why, config, step, time, worst));
}

/// A start's largest overlap: refused above max_overlap_fraction (InvalidParameter: a bad start
/// is the input's fault, not the run's); above warn_overlap_fraction, a warning naming the pair,
/// how much, and where.
inline void check_initial_overlap(const ParticleStore& p, const Worst& worst,
                                  const SimulationConfig& config) {
    if (worst.ratio > config.max_overlap_fraction)
        throw InvalidParameter(
            overlap_description(p, worst), worst.ratio,
            "[0, max_overlap_fraction = " + std::to_string(config.max_overlap_fraction) + "]");
    if (config.warnings == nullptr || !(worst.ratio > config.warn_overlap_fraction))
        return;
    std::ostream& out = *config.warnings;
    out << "asperity: warning: initial overlap / radius " << worst.ratio << " > "
        << "warn_overlap_fraction " << config.warn_overlap_fraction << " between particle id "
        << p.id(worst.i);
    if (worst.wall >= 0)
        out << " and wall " << worst.wall;
    else
        out << " and particle id " << p.id(worst.j);
    out << " at x = ";
    print_vector(out, p.position(worst.i));
    out << " m: the contact starts with a large stored energy (check the initial packing)\n";
}

} // namespace asperity::dem::detail
