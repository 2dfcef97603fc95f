#pragma once
// The particle-dynamics engine, composed at compile time:
//   Simulation<Model, Neighbours, Integrator, Boundary, Walls...>
// e.g. Simulation<Contact<Hertz, Viscoelastic, HistorySpring>, VerletList, VelocityVerlet<>,
//                 Periodic<Axis::x, Axis::y>, PlaneWall, WallGroup<WallGroupFreeAxis>>.
//
// One step (docs/engine-core.md):
//   1. walls move to the force time (ParticleWall members placed rigidly, SurfaceWall move_to)
//   2. integrator.advance_positions (free particles), with the displacement check
//   3. neighbour update: if needed, wrap into the periodic box, detach history -> (re-sort) ->
//      build -> attach history
//   4. forces: gravity, pair loop over the half list (blocks, optionally threaded), analytic
//      walls, wall loads, instability guard, observer's add_forces
//   5. integrator.advance_velocities; time += dt; NaN guard
// With threads, 2 to 5 run in one parallel region when no rebuild is due and no observer
// takes part (advance), else 4 and 5 do.
// Contact histories are evaluated with the old state and committed once per step.
#include "asperity/core/error.hpp"
#include "asperity/core/inline.hpp"
#include "asperity/core/lanes.hpp"
#include "asperity/core/type_pair_table.hpp"
#include "asperity/dem/boundary/concepts.hpp"
#include "asperity/dem/contact/geometry.hpp"
#include "asperity/dem/history/contact_history.hpp"
#include "asperity/dem/history/wall_contact_history.hpp"
#include "asperity/dem/integrate/concepts.hpp"
#include "asperity/dem/neighbor/concepts.hpp"
#include "asperity/dem/particles/bounding_box.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/particles/spatial_order.hpp"
#include "asperity/dem/simulation/contact_record.hpp"
#include "asperity/dem/simulation/detail/parallel.hpp"
#include "asperity/dem/simulation/simulation_config.hpp"
#include "asperity/dem/simulation/step_energy.hpp"
#include "asperity/dem/wall/concepts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace asperity::dem {

/// A composed contact model (asperity::dem::Contact<...>) usable by the engine.
template <class M>
concept ContactModel = requires(const typename M::params& p, const ContactGeometry& g,
                                const typename M::state& s, double r_eff) {
    { M::evaluate(p, g, s) } -> std::same_as<typename M::result>;
    { M::interaction_range(p, r_eff) } -> std::convertible_to<double>;
};

/// An observer with none of the optional hooks (Simulation::step()).
struct NoObserver {};

template <ContactModel Model, NeighbourStructure Neighbours, Integrator Integ, Boundary Bnd,
          Wall... Walls>
class Simulation {
public:
    using model = Model;
    using params = typename Model::params;
    using state = typename Model::state;
    using result = typename Model::result;
    using Index = ParticleStore::Index;
    static constexpr std::size_t wall_count = sizeof...(Walls);

    /// pair_params: one entry per type pair, including the rows of the analytic walls' types;
    /// every pair of a particle type present (and of a wall type with a particle type) must be
    /// set. Throws InvalidParameter for bad settings, a time step above the reject fraction, a
    /// periodic box shorter than twice the neighbour cut-off, a wall group without particles,
    /// or a start with an overlap beyond max_overlap_fraction.
    Simulation(ParticleStore particles, TypePairTable<params> pair_params,
               const SimulationConfig& config, Bnd boundary = Bnd{},
               Neighbours neighbours = Neighbours{}, Walls... walls)
        : particles_(std::move(particles)), params_(std::move(pair_params)), config_(config),
          boundary_(std::move(boundary)), neighbours_(std::move(neighbours)),
          walls_(std::move(walls)...), cutoff_(validate_and_cutoff()) {
        check_time_step();
        initial_forces();
    }

    // ---- stepping ------------------------------------------------------------------------------
    /// One time step without observation.
    void step() {
        NoObserver none;
        step(none);
    }

    /// One time step with an observer, whose optional members are called:
    ///  - on_contact(const ContactRecord<result>&): every interacting contact (pairs, and each
    ///    particle's analytic-wall contacts once the rows below it are done). With threads > 1
    ///    the blocks of an observed step run one after the other on the calling thread, so
    ///    results stay bit-identical to unobserved steps.
    ///  - add_forces(ParticleStore&, double time): after the contact forces, before the
    ///    velocities are advanced: extra body forces (drag while settling, fields).
    template <class Observer>
    void step(Observer& observer) {
        const double dt = config_.time_step;
        if (particles_.layout_version() != bound_layout_)
            initial_forces();
        const double t = time_ + Integ::force_time_fraction * dt; // when forces are evaluated
        // The walls first (their motion depends on the last loads, not on the free particles),
        // so the displacement check can ride along with the drift.
        move_walls(t, dt);
        wrap_prescribed();
        if (config_.track_energy)
            advance<ForcePass{.commit = true, .energy = true, .kick = true}>(observer, t, dt);
        else
            advance<ForcePass{.commit = true, .energy = false, .kick = true}>(observer, t, dt);
        time_ += dt;
        ++steps_;
        check_finite();
    }

    /// Recomputes forces, torques, wall loads and contact energies for the current positions
    /// and velocities without advancing time or committing contact history (repeatable: for
    /// benchmarks of the force loop, and after editing particles by hand).
    void refresh_forces() {
        update_neighbours();
        forget_wall_candidates(); // the walls may have been moved by hand
        NoObserver none;
        compute_forces<ForcePass{.commit = false, .energy = true}>(none, time_);
    }

    /// n steps without observation.
    void run(std::size_t n) {
        for (std::size_t s = 0; s < n; ++s)
            step();
    }

    // ---- state -----------------------------------------------------------------------------
    /// The particles. Adding, removing or re-sorting them between steps is allowed (forces and
    /// neighbours are rebuilt at the next step); history of surviving pairs is kept.
    [[nodiscard]] ParticleStore& particles() noexcept { return particles_; }
    [[nodiscard]] const ParticleStore& particles() const noexcept { return particles_; }
    [[nodiscard]] double time() const noexcept { return time_; }
    [[nodiscard]] std::uint64_t step_count() const noexcept { return steps_; }
    [[nodiscard]] double time_step() const noexcept { return config_.time_step; }
    [[nodiscard]] const SimulationConfig& config() const noexcept { return config_; }
    [[nodiscard]] const Bnd& boundary() const noexcept { return boundary_; }
    [[nodiscard]] const Neighbours& neighbours() const noexcept { return neighbours_; }
    [[nodiscard]] const Integ& integrator() const noexcept { return integrator_; }
    [[nodiscard]] const TypePairTable<params>& pair_params() const noexcept { return params_; }
    [[nodiscard]] const PairCutoff& cutoff() const noexcept { return cutoff_; }
    [[nodiscard]] const ContactHistory<state>& pair_history() const noexcept { return history_; }
    [[nodiscard]] const WallContactHistory<state>& wall_history() const noexcept {
        return wall_history_;
    }
    /// Neighbour rebuilds so far (re-sorting happens at every config.sort_interval-th).
    [[nodiscard]] std::uint64_t rebuild_count() const noexcept { return rebuilds_; }
    /// Restores time and step count (checkpoint restart).
    void set_clock(double time, std::uint64_t steps) noexcept {
        time_ = time;
        steps_ = steps;
    }
    /// Checkpoint restart, before restore_history: puts the particles into the saved index
    /// order (`ids`, one per particle), re-binds the wall groups (restore their state first),
    /// rebuilds the neighbour list as the saved run built it, from `build_positions` (its
    /// positions at that build, in the saved order; empty: from the current positions, for
    /// structures rebuilt every step), and sets the rebuild counter and the wall loads of the
    /// last force evaluation. The list, its block partition and the re-sorting steps then
    /// match the saved run's. Forces, positions and velocities in the store are kept.
    void restore_layout(std::span<const ParticleStore::Id> ids,
                        std::span<const Vec3> build_positions, std::uint64_t rebuilds,
                        const std::array<WallLoad, wall_count>& loads) {
        const std::size_t n = particles_.owned_count();
        if (ids.size() != n || (!build_positions.empty() && build_positions.size() != n))
            throw InvalidParameter("saved particle count", static_cast<double>(ids.size()),
                                   "owned_count() = " + std::to_string(n));
        std::vector<Index> order(n);
        for (std::size_t s = 0; s < n; ++s) {
            const auto i = particles_.index_of(ids[s]);
            if (!i)
                throw InvalidParameter("saved particle id", static_cast<double>(ids[s]),
                                       "an id of this Simulation's particles");
            order[s] = *i;
        }
        particles_.reorder(order);
        bind_walls();
        auto x = particles_.positions();
        std::vector<Vec3> now;
        if (!build_positions.empty()) {
            now.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n));
            std::copy(build_positions.begin(), build_positions.end(), x.begin());
        }
        build_neighbours();
        partition_blocks(); // at the build positions, as the saved run
        if (!now.empty())
            std::copy(now.begin(), now.end(), x.begin());
        history_.attach(neighbours_.pairs(), particles_);
        rebuilds_ = rebuilds;
        force_rebuild_ = false;
        wall_loads_ = loads;
    }
    /// Replaces the pair history by `pairs` (installed into the current neighbour list) and the
    /// wall history by `walls`, keeping the forces in the store, so a checkpointed run
    /// continues bit-for-bit. Returns the number of pair entries installed: fewer than given
    /// means a saved pair is not listed for the current positions.
    std::size_t
    restore_history(const std::vector<typename ContactHistory<state>::KeyedEntry>& pairs,
                    const std::vector<std::pair<WallContactKey, state>>& walls) {
        history_.restore(pairs);
        const std::size_t installed = history_.attach(neighbours_.pairs(), particles_);
        wall_history_.restore(walls, particles_);
        return installed;
    }

    /// Wall number k of the pack.
    template <std::size_t K>
    [[nodiscard]] auto& wall() noexcept {
        return std::get<K>(walls_);
    }
    template <std::size_t K>
    [[nodiscard]] const auto& wall() const noexcept {
        return std::get<K>(walls_);
    }
    /// Force and torque the free particles exerted on wall k at the last force evaluation.
    [[nodiscard]] const WallLoad& wall_load(std::size_t k) const { return wall_loads_.at(k); }
    /// Contact energy terms of the last force evaluation (pairs only with track_energy).
    [[nodiscard]] const StepEnergy& step_energy() const noexcept { return energy_; }
    /// Largest overlap / min(R_i, R_j) at the last force evaluation.
    [[nodiscard]] double max_overlap_ratio() const noexcept { return worst_.ratio; }

    /// Kinetic energy [J] of the free particles, translational + rotational.
    [[nodiscard]] double kinetic_energy() const noexcept {
        double e = 0.0;
        for (Index i = 0; i < particles_.owned_count(); ++i)
            if (particles_.is_free(i))
                e += 0.5 * particles_.mass(i) * particles_.velocity(i).squaredNorm() +
                     0.5 * particles_.inertia(i) * particles_.angular_velocity(i).squaredNorm();
        return e;
    }
    /// Memory [bytes] held by the particles, the neighbour list and the history.
    [[nodiscard]] std::size_t bytes() const noexcept {
        std::size_t b = particles_.bytes() + neighbours_.pairs().bytes() + history_.bytes();
        if constexpr (requires { neighbours_.bytes(); })
            b += neighbours_.bytes() - neighbours_.pairs().bytes();
        for (const Block& block : blocks_)
            b += (block.force.capacity() + block.torque.capacity()) * sizeof(Vec3) +
                 block.foreign.capacity() * sizeof(std::uint32_t);
        return b;
    }

private:
    // What a force evaluation does besides forces: commit the contact history (a step), sum
    // the contact energies (the compiler drops the energy terms of every law when not), and
    // advance the velocities (the second half of a step: advance_velocities).
    struct ForcePass {
        bool commit;
        bool energy;
        bool kick = false;
    };
    struct Worst {
        double ratio = 0.0;
        Index i = 0;
        Index j = 0;
        std::int32_t wall = -1; // analytic wall index, -1 for a pair
    };
    // Rows [row_begin, row_end) of the half list. The block adds the forces on its own rows'
    // particles straight into the store, and those on other particles (partners across a block
    // boundary) into its spill buffers, indexed from spill_lo. Only the entries of `foreign`
    // (found when the list is built) are zeroed, written and reduced: with periodic seams the
    // span is most of the store, the foreign particles a few per cent of it.
    struct Block {
        std::size_t row_begin = 0, row_end = 0;
        std::vector<std::uint32_t> foreign; // partners outside the own rows, ascending
        std::size_t spill_lo = 0;           // foreign.front(): where the spill buffers start
        std::vector<Vec3> force, torque;    // spill buffers (threads > 1), reduced in block order
        StepEnergy energy;
        Worst worst;
    };
    struct WallCommit { // an active wall contact's new state; the particle's id is looked up
        std::uint32_t wall, key; // at the merge (its array is cold during the sweep)
        Index index;
        state next;
    };
    struct WallPart { // one particle range of the analytic-wall pass
        std::vector<WallCommit> commits;
        std::array<WallLoad, wall_count> loads{};
        StepEnergy energy;
        Worst worst;
    };
    // Where one part's pass over one analytic wall stands (WallSweep).
    struct WallCursor {
        const Index* next = nullptr; // the candidates still to visit, if the wall keeps a list
        const Index* end = nullptr;
        Index scan = 0; // else every particle from here on
        bool listed = false;
        typename WallContactHistory<state>::Reader history;
    };
    // One force block's pass over the analytic walls for its particles, [.., end), advanced by
    // the block's pair sweep (sift_block) so that a particle meets the walls right after its row.
    struct WallSweep {
        std::array<WallCursor, wall_count> walls;
        Index end = 0;
        Index due = 0; // no cursor has a particle left below this
    };
    static constexpr bool has_surface_walls = (SurfaceWall<Walls> || ...);
    // The free particles near one BoundedApproachWall (wall_candidates), ascending.
    struct WallCandidates {
        std::vector<Index> near;
        double wall_time = 0.0; // when the walls stood where the list was made [s]
        bool valid = false;
    };

    // ---- set-up ----------------------------------------------------------------------------
    PairCutoff validate_and_cutoff() {
        check::positive("time_step", config_.time_step, "s");
        check::in_range("max_overlap_fraction", config_.max_overlap_fraction, 0.0, 1.0);
        if (!(config_.max_overlap_fraction > 0.0))
            throw InvalidParameter("max_overlap_fraction", config_.max_overlap_fraction, "(0, 1]");
        if (config_.threads < 1)
            throw InvalidParameter("threads", 0.0, "[1, inf)");
        if (config_.layer_particles < 1)
            throw InvalidParameter("layer_particles", 0.0, "[1, inf)");
        for (int a = 0; a < 3; ++a)
            check::finite("gravity", config_.gravity[a]);
        if (particles_.empty())
            throw InvalidParameter("particle count", 0.0, "[1, inf)");
        const std::size_t types = params_.type_count();
        std::vector<char> present(types, 0);
        double max_radius = 0.0;
        for (Index i = 0; i < particles_.owned_count(); ++i) {
            if (particles_.type(i) >= types)
                throw InvalidParameter("type of particle id " + std::to_string(particles_.id(i)),
                                       particles_.type(i),
                                       "[0, " + std::to_string(types - 1) + "] (pair table)");
            present[particles_.type(i)] = 1;
            max_radius = std::max(max_radius, particles_.radius(i));
        }
        std::vector<char> wall_type(types, 0);
        std::apply(
            [&](auto&... w) {
                (
                    [&](auto& wall) {
                        if constexpr (SurfaceWall<std::decay_t<decltype(wall)>>) {
                            if (wall.type() >= types)
                                throw InvalidParameter("wall type", wall.type(),
                                                       "[0, " + std::to_string(types - 1) + "]");
                            wall_type[wall.type()] = 1;
                        }
                    }(w),
                    ...);
            },
            walls_);
        TypePairTable<double> range(types);
        for (std::size_t a = 0; a < types; ++a)
            for (std::size_t b = a; b < types; ++b) {
                const bool needed =
                    (present[a] && (present[b] || wall_type[b])) || (present[b] && wall_type[a]);
                double r = 0.0;
                if (needed)
                    r = Model::interaction_range(params_.at(a, b), max_radius);
                range.set(a, b, check::non_negative("interaction range", r, "m"));
            }
        PairCutoff cutoff(std::move(range), max_radius);
        const double reach = 2.0 * (2.0 * max_radius + cutoff.max_range() + neighbours_.skin());
        for (int a = 0; a < 3; ++a)
            if (boundary_.is_periodic(a)) {
                const double length = boundary_.hi()[a] - boundary_.lo()[a];
                if (!(length >= reach))
                    throw InvalidParameter(
                        std::string("periodic box length ") + "xyz"[a], length,
                        "[2 x largest neighbour cut-off = " + std::to_string(reach) + " m, inf)");
            }
        return cutoff;
    }

    void check_time_step() const {
        const TimeStepCheck& c = config_.time_step_check;
        if (c.override_check)
            return;
        check::positive("time_step_check.reference (TimeStepCheck::rayleigh or hertz_*, or "
                        "override_check)",
                        c.reference, "s");
        check::positive("time_step_check.reject_fraction", c.reject_fraction);
        check::in_range("time_step_check.warn_fraction", c.warn_fraction, 0.0, c.reject_fraction);
        const double dt = config_.time_step;
        if (dt > c.reject_fraction * c.reference) {
            std::ostringstream range;
            range.precision(6);
            range << "(0, " << c.reject_fraction << " x reference step " << c.reference
                  << " s] (reduce dt, raise reject_fraction, or set override_check)";
            throw InvalidParameter("time_step", dt, range.str());
        }
        if (dt > c.warn_fraction * c.reference && config_.warnings != nullptr)
            *config_.warnings << "asperity: warning: time step " << dt << " s is "
                              << dt / c.reference << " of the reference step " << c.reference
                              << " s (warning above " << c.warn_fraction << ")\n";
    }

    // Forces at the current time without committing history (the first step of a Verlet
    // integrator needs F(t0)); a bad start is InvalidParameter, not SimulationUnstable.
    void initial_forces() {
        bind_walls();
        move_walls(time_, 0.0);
        force_rebuild_ = true;
        update_neighbours();
        NoObserver none;
        compute_forces<ForcePass{.commit = false, .energy = true}>(none, time_);
        if (worst_.ratio > config_.max_overlap_fraction)
            throw InvalidParameter(
                overlap_description(), worst_.ratio,
                "[0, max_overlap_fraction = " + std::to_string(config_.max_overlap_fraction) + "]");
    }

    void bind_walls() {
        std::apply(
            [&](auto&... w) {
                (
                    [&](auto& wall) {
                        if constexpr (ParticleWall<std::decay_t<decltype(wall)>>)
                            wall.bind(particles_);
                    }(w),
                    ...);
            },
            walls_);
        prescribed_.clear();
        for (Index i = 0; i < particles_.owned_count(); ++i)
            if (particles_.motion(i) == Motion::prescribed)
                prescribed_.push_back(i);
        bound_layout_ = particles_.layout_version();
    }

    // ---- step parts ------------------------------------------------------------------------
    void move_walls(double t, double dt) {
        wall_time_ = t;
        std::size_t k = 0;
        std::apply(
            [&](auto&... w) {
                (
                    [&](auto& wall) {
                        if constexpr (ParticleWall<std::decay_t<decltype(wall)>>)
                            wall.move_to(particles_, t, dt, wall_loads_[k], config_.gravity);
                        else
                            wall.move_to(t);
                        ++k;
                    }(w),
                    ...);
            },
            walls_);
    }

    // Integrators that take particle parts get the force blocks' (element-wise loops: the
    // result does not depend on it; each particle stays on the core that computes its forces).
    // Returns whether the neighbours need a rebuild. Where the structure checks a particle
    // range and the integrator takes a per-part hook, the displacement check runs on each
    // part's thread right after its drift: one parallel region less per step.
    [[nodiscard]] bool advance_positions(double dt) {
        if constexpr (checks_on_parts) {
            start_drift();
            drift_parts(dt);
            return drifted_out();
        } else {
            if constexpr (requires { integrator_.advance_positions(particles_, dt, parts()); })
                integrator_.advance_positions(particles_, dt, parts());
            else
                integrator_.advance_positions(particles_, dt);
            return needs_rebuild();
        }
    }
    static constexpr bool checks_on_parts =
        requires(const Integ& integrator, Neighbours& list, ParticleStore& p, const Bnd& boundary,
                 detail::Parts parts, std::size_t k) {
        list.outdated(p);
        list.moved_beyond(p, boundary, k, k);
        integrator.advance_positions(p, 1.0, parts, detail::NoPartHook{});
    };
    // The three pieces of advance_positions where the displacement check rides along: before
    // the drift; the drift, over parts() (inside a parallel region: this thread's parts);
    // whether a particle drifted out of its skin (after all parts are done).
    void start_drift() {
        // An outdated list's reference positions do not apply: a rebuild is due anyway.
        drift_outdated_ = neighbours_.outdated(particles_);
        part_moved_.assign(parts_.size() - 1, 0);
    }
    void drift_parts(double dt) {
        integrator_.advance_positions(
            particles_, dt, parts(), [&](std::size_t part, std::size_t begin, std::size_t end) {
                if (!drift_outdated_)
                    part_moved_[part] = neighbours_.moved_beyond(particles_, boundary_, begin, end);
            });
    }
    [[nodiscard]] bool drifted_out() const {
        return drift_outdated_ ||
               std::ranges::any_of(part_moved_, [](std::uint8_t moved) { return moved; }) ||
               neighbours_.moved_beyond(particles_, boundary_, particles_.owned_count(),
                                        particles_.total_count()); // ghosts
    }

    static constexpr bool kicks_on_parts =
        requires(const Integ& integrator, ParticleStore& p, detail::Parts parts) {
        integrator.advance_velocities(p, 1.0, parts, detail::NoPartHook{});
    };
    // The NaN guard's sums (check_finite) ride along on each part's thread where the integrator
    // takes a per-part hook: one parallel region less per step (docs/engine-core.md, Threads).
    // Inside a parallel region (force_pass), each thread advances its own parts.
    void advance_velocities(double dt) {
        const auto sum_positions = [x = particles_.positions(),
                                    this](std::size_t part, std::size_t begin, std::size_t end) {
            double sum = 0.0;
            for (std::size_t i = begin; i < end; ++i)
                sum += x[i].sum();
            part_sums_[part] = sum;
        };
        if constexpr (kicks_on_parts) {
            integrator_.advance_velocities(particles_, dt, parts(), sum_positions);
        } else {
            if constexpr (requires { integrator_.advance_velocities(particles_, dt, parts()); })
                integrator_.advance_velocities(particles_, dt, parts());
            else
                integrator_.advance_velocities(particles_, dt);
            detail::for_each_part(parts_, particles_.owned_count(), sum_positions);
        }
    }
    // Thread t's particles are [parts_[t], parts_[t + 1]): the rows of force block t.
    [[nodiscard]] detail::Parts parts() const noexcept { return parts_; }

    // Free particles are wrapped into the periodic box at every neighbour rebuild (between
    // rebuilds they stay within skin / 2 of it); wall-group members, whose positions the groups
    // recompute from their reference every step, are wrapped every step.
    void wrap_positions() noexcept {
        auto x = particles_.positions();
        for (std::size_t i = 0; i < particles_.owned_count(); ++i)
            boundary_.wrap(x[i]);
    }
    void wrap_prescribed() noexcept {
        auto x = particles_.positions();
        for (const Index i : prescribed_)
            boundary_.wrap(x[i]);
    }

    void update_neighbours() {
        wrap_prescribed();
        update_neighbours(needs_rebuild());
    }
    void update_neighbours(bool due) {
        if (!force_rebuild_ && !due)
            return;
        force_rebuild_ = false;
        wrap_positions();
        history_.detach(neighbours_.pairs(), particles_);
        const std::uint64_t builds = rebuilds_++;
        if (config_.sort_interval > 0 && builds % config_.sort_interval == 0) {
            sort_particles();
            bind_walls();
        }
        build_neighbours();
        history_.attach(neighbours_.pairs(), particles_);
        partition_blocks();
    }

    // The layers of the re-sort are cut across the axis with the smallest area across it (from
    // the particles' extent), doubled on a periodic axis, whose cut has a second interface at
    // the periodic face: the smallest layers (a partner is at most one layer away in memory) and
    // the flattest force-block interfaces. A layer of more than config_.layer_particles is cut
    // into bands. The 3 400 and 30 600 beds (11 d x 11 d and 33 d x 33 d, 25 d deep) are
    // layered in z; the 275 400 bed (99 d x 99 d) in x, in two bands along y.
    void sort_particles() {
        const std::size_t n = particles_.owned_count();
        if (n == 0)
            return;
        const double cell = 2.0 * cutoff_.max_radius();
        const auto [lo, hi] = bounding_box(particles_.positions().first(n));
        const int axis = layer_axis(hi - lo);
        particles_.reorder(
            layer_order(particles_, cell, axis,
                        layer_strips(n, hi[axis] - lo[axis], cell, config_.layer_particles)));
    }
    [[nodiscard]] int layer_axis(const Vec3& extent) const {
        double best = std::numeric_limits<double>::infinity();
        int axis = 2;
        for (int a = 2; a >= 0; --a) { // ties go to z, then y
            const double area =
                extent[(a + 1) % 3] * extent[(a + 2) % 3] * (boundary_.is_periodic(a) ? 2.0 : 1.0);
            if (area < best) {
                best = area;
                axis = a;
            }
        }
        return axis;
    }

    // Structures that can split their check over parts() and their build over threads get
    // them (their answer and list do not depend on it).
    [[nodiscard]] bool needs_rebuild() const {
        if constexpr (requires { neighbours_.needs_rebuild(particles_, boundary_, parts()); })
            return neighbours_.needs_rebuild(particles_, boundary_, parts());
        else
            return neighbours_.needs_rebuild(particles_, boundary_);
    }
    void build_neighbours() {
        forget_wall_candidates();
        if constexpr (requires {
                          neighbours_.build(particles_, boundary_, cutoff_, config_.threads);
                      })
            neighbours_.build(particles_, boundary_, cutoff_, config_.threads);
        else
            neighbours_.build(particles_, boundary_, cutoff_);
    }

    // A listed pair is closer than its cut-off + skin at the build and each particle moved less
    // than skin / 2 since (and is at most skin / 2 outside the box, which is wrapped at every
    // rebuild): no partner is farther than this, and a row farther than this from every
    // periodic face sees all its partners directly, without the minimum image.
    [[nodiscard]] double image_margin() const noexcept {
        return 2.0 * cutoff_.max_radius() + cutoff_.max_range() + 2.0 * neighbours_.skin();
    }

    // Blocks of consecutive rows of about equal cost. A pair within interaction range costs
    // about twenty times a listed pair out of it (callgrind: ~300 against ~15 instructions), and
    // a pair seen through a periodic face about as much again (its partner sits far away in the
    // spatial order: a cache miss). With these weights the two blocks of the 30 600 bed take
    // about equal times (1.02:1; 0.88:1 without the face term, and 2 threads 5 % slower). Every
    // row also costs 5 for its particle's share of the per-particle passes, which run on the
    // same parts (kick, drift, reset, guard: ~25 cycles, against ~100-150 for a contact): in a
    // gas, with few contacts, those passes dominate and would otherwise be split unevenly
    // (2 threads, 30 600 gas: +3..10 %; beds unchanged). A particle's contact with a surface
    // wall costs 45: the wall pass of the block that owns the row visits it, scalar, with its
    // history lookup and commit (the 3 400 bed's ~100 floor contacts are all in the bottom
    // block: unweighted, its thread did 4.6 % more work than the other, measured with both
    // threads on one core; -1.3 % with the weight). Judged at the positions of the build
    // (restore_layout calls this before it puts the current positions back), so a restart gets
    // the saved run's partition.
    void partition_blocks() {
        const HalfPairList& list = neighbours_.pairs();
        const std::size_t nb = config_.threads;
        blocks_.resize(nb);
        const std::size_t rows = list.rows();
        if (nb > 1)
            measure_row_costs();
        const double total =
            nb > 1 ? std::accumulate(row_cost_.begin(), row_cost_.end(), 0.0) : 0.0;
        const double per_block = total / static_cast<double>(nb);
        std::size_t row = 0;
        double before = 0.0; // cost of rows [0, row)
        for (std::size_t b = 0; b < nb; ++b) {
            blocks_[b].row_begin = row;
            if (b + 1 == nb)
                row = rows;
            else
                for (; row < rows && before < per_block * static_cast<double>(b + 1); ++row)
                    before += row_cost_[row];
            blocks_[b].row_end = row;
        }
        parts_.resize(nb + 1);
        for (std::size_t b = 0; b < nb; ++b)
            parts_[b] = blocks_[b].row_begin;
        parts_[nb] = rows;
        part_sums_.assign(nb, 0.0);
        if (nb > 1) // each block on the thread that will run it
            detail::for_each_part(parts_, rows, [&](std::size_t b, std::size_t, std::size_t) {
                find_foreign(blocks_[b]);
            });
    }

    // row_cost_[i] for every row, split over the current parts (a flowing system rebuilds
    // every few hundred steps; each row's cost is independent of the split).
    void measure_row_costs() {
        constexpr double in_range_weight = 20.0, through_face_weight = 20.0, row_weight = 5.0,
                         wall_contact_weight = 45.0;
        const HalfPairList& list = neighbours_.pairs();
        row_cost_.resize(list.rows());
        const auto x = particles_.positions();
        const auto radius = particles_.radii();
        const auto type = particles_.types();
        const double margin = image_margin();
        detail::for_each_part(
            parts_, list.rows(), [&](std::size_t, std::size_t begin, std::size_t end) {
                for (std::size_t i = begin; i < end; ++i) {
                    double cost = row_weight + wall_contact_weight * surface_wall_contacts(i);
                    const bool near_face = boundary_.near_face(x[i], margin);
                    for (const std::uint32_t j : list.row(i)) {
                        const double cut = radius[i] + radius[j] + cutoff_.range(type[i], type[j]);
                        const Vec3 direct = x[i] - x[j];
                        const Vec3 branch = near_face ? boundary_.minimum_image(direct) : direct;
                        cost += branch.squaredNorm() < cut * cut ? in_range_weight : 1.0;
                        if (branch != direct)
                            cost += through_face_weight;
                    }
                    row_cost_[i] = cost;
                }
            });
    }

    // The points where row i's particle, if free, is within interaction range of a surface wall.
    [[nodiscard]] double surface_wall_contacts(std::size_t i) const {
        std::size_t count = 0;
        if constexpr (has_surface_walls) {
            if (i >= particles_.owned_count() || !particles_.is_free(i))
                return 0.0;
            std::apply(
                [&](const auto&... walls) {
                    (
                        [&](const auto& wall) {
                            if constexpr (SurfaceWall<std::decay_t<decltype(wall)>>)
                                count += wall_points_near(wall, static_cast<Index>(i), 0.0);
                        }(walls),
                        ...);
                },
                walls_);
        }
        return static_cast<double>(count);
    }

    // The partners of the block's rows outside them, ascending, and its spill buffers.
    void find_foreign(Block& block) const {
        const HalfPairList& list = neighbours_.pairs();
        block.foreign.clear();
        for (std::size_t k = list.offsets[block.row_begin]; k < list.offsets[block.row_end]; ++k)
            if (const std::uint32_t j = list.partners[k]; j < block.row_begin || j >= block.row_end)
                block.foreign.push_back(j);
        std::sort(block.foreign.begin(), block.foreign.end());
        block.foreign.erase(std::unique(block.foreign.begin(), block.foreign.end()),
                            block.foreign.end());
        block.spill_lo = block.foreign.empty() ? 0 : block.foreign.front();
        const std::size_t span =
            block.foreign.empty() ? 0 : block.foreign.back() + std::size_t{1} - block.spill_lo;
        block.force.resize(span);
        block.torque.resize(span);
    }

    template <class Observer>
    static constexpr bool observes_contacts = requires(Observer& o) {
        o.on_contact(std::declval<ContactRecord<result>>());
    };
    template <class Observer>
    static constexpr bool adds_forces = requires(Observer& o, ParticleStore& p) {
        o.add_forces(p, 0.0);
    };
    // Whether the velocities can be advanced on the force region's threads, each kicking the
    // particles it has just reduced: nothing may come between (an observer's add_forces).
    template <ForcePass P, class Observer>
    static constexpr bool kick_in_force_pass = (P.kick && kicks_on_parts) && !adds_forces<Observer>;
    // Whether a whole step, drift to kick, can run in one parallel region.
    template <class Observer>
    static constexpr bool
        one_region_steps = (detail::has_openmp && checks_on_parts) && kicks_on_parts &&
                           !observes_contacts<Observer> && !adds_forces<Observer>;

    // The drift, the neighbour update, the forces and the velocities of a step. With threads
    // and nothing serial between them (no rebuild due, no observer) they run in one parallel
    // region, synchronised twice: a fork and a join less than a region for each of the drift,
    // the forces and the kick (docs/engine-core.md, Threads).
    template <ForcePass P, class Observer>
    void advance(Observer& observer, double t, double dt) {
        if constexpr (one_region_steps<Observer>) {
            if (blocks_.size() > 1 && !force_rebuild_) {
                // Where the surface walls look for candidates depends on the walls' motion,
                // which is done: ready before the drift, as after it.
                prepare_surface_walls();
                start_drift();
                bool rebuild = false;
                detail::run_on_threads(blocks_.size(), [&] {
                    drift_parts(dt);
                    ASPERITY_OMP_BARRIER
                    // The same answer on every thread: all parts are done and nothing writes.
                    const bool out = drifted_out();
                    if (!out)
                        force_pass<P>(observer);
                    if (detail::thread_number() == 0)
                        rebuild = out;
                });
                if (!rebuild) {
                    finish_forces<P>(observer, t, true);
                    return;
                }
                update_neighbours(true);
                compute_forces<P>(observer, t);
                return;
            }
        }
        update_neighbours(advance_positions(dt));
        compute_forces<P>(observer, t);
    }

    template <ForcePass P, class Observer>
    void compute_forces(Observer& observer, double t) {
        const std::size_t n = particles_.owned_count();
        const std::size_t nb = blocks_.size();
        prepare_surface_walls();
        const bool threaded = nb > 1 && !observes_contacts<Observer> && detail::has_openmp;
        if (!threaded) {
            reset_forces(0, n);
            for (std::size_t b = 0; b < nb; ++b)
                run_block<P>(b, observer);
            if (nb > 1)
                reduce_blocks(0, n);
        } else {
            // One parallel region per force evaluation: body forces, blocks, reduction, and
            // the velocities where kick_in_force_pass.
            detail::run_on_threads(nb, [&] { force_pass<P>(observer); });
        }
        finish_forces<P>(observer, t, threaded);
    }

    // One thread's share of a force evaluation, inside a parallel region of blocks_.size()
    // threads: body forces, its blocks, the reduction of its particles, and their velocities
    // where kick_in_force_pass.
    template <ForcePass P, class Observer>
    void force_pass(Observer& observer) {
        const std::size_t n = particles_.owned_count();
        const std::size_t nb = blocks_.size();
        const auto tc = static_cast<std::size_t>(detail::thread_count());
        const auto tn = static_cast<std::size_t>(detail::thread_number());
        // Thread tn resets and reduces the particles of its blocks.
        for (std::size_t b = tn; b < nb; b += tc)
            reset_forces(std::min(parts_[b], n), std::min(parts_[b + 1], n));
        // No barrier: block b writes the store's entries of its own rows only (the rest goes
        // to its spill buffers), which this thread has just reset.
        for (std::size_t b = tn; b < nb; b += tc)
            run_block<P>(b, observer);
        ASPERITY_OMP_BARRIER
        for (std::size_t b = tn; b < nb; b += tc)
            reduce_blocks(std::min(parts_[b], n), std::min(parts_[b + 1], n));
        if constexpr (kick_in_force_pass<P, Observer>)
            advance_velocities(config_.time_step); // this thread's parts
    }

    // The serial end of a force evaluation; threaded: whether force_pass ran on threads (and
    // so has advanced the velocities where kick_in_force_pass).
    template <ForcePass P, class Observer>
    void finish_forces(Observer& observer, double t, bool threaded) {
        energy_ = StepEnergy{};
        worst_ = Worst{};
        for (const Block& block : blocks_) {
            energy_ += block.energy;
            if (block.worst.ratio > worst_.ratio)
                worst_ = block.worst;
        }
        merge_surface_walls<P>();
        measure_particle_walls();
        if constexpr (P.commit) {
            if (worst_.ratio > config_.max_overlap_fraction)
                throw SimulationUnstable(instability_message(overlap_description()));
        }
        if constexpr (adds_forces<Observer>)
            observer.add_forces(particles_, t);
        if constexpr (P.kick)
            if (!threaded || !kick_in_force_pass<P, Observer>)
                advance_velocities(config_.time_step);
    }

    // Gravity on free particles, zero torque, for particles [begin, end).
    void reset_forces(std::size_t begin, std::size_t end) noexcept {
        auto f = particles_.forces();
        auto tq = particles_.torques();
        const auto m = particles_.masses();
        const auto motion = particles_.motions();
        const Vec3 g = config_.gravity;
        for (std::size_t i = begin; i < end; ++i) {
            f[i] = motion[i] == Motion::free ? Vec3(m[i] * g) : Vec3::Zero();
            tq[i] = Vec3::Zero();
        }
    }

    // Adds the blocks' spill buffers to the store, in block order, for particles [begin, end).
    void reduce_blocks(std::size_t begin, std::size_t end) noexcept {
        auto f = particles_.forces();
        auto tq = particles_.torques();
        for (const Block& block : blocks_) {
            const auto from = std::lower_bound(block.foreign.begin(), block.foreign.end(), begin);
            for (auto j = from; j != block.foreign.end() && *j < end; ++j) {
                f[*j] += block.force[*j - block.spill_lo];
                tq[*j] += block.torque[*j - block.spill_lo];
            }
        }
    }

    // Everything the pair kernel reads, gathered once per block as raw pointers and local
    // copies (the force stores cannot alias them, so they stay in registers).
    struct Kernel {
        const std::uint32_t* offsets;
        const std::uint32_t* partners;
        std::uint32_t last_pair; // partners[last_pair] is the list's last entry
        state* states;
        std::uint8_t* active;
        const Vec3* x;
        const Vec3* v;
        const Vec3* w;
        const double* radius;
        const double* mass;
        const double* inverse_mass;
        const std::uint32_t* type;
        Vec3* force;  // the store's
        Vec3* torque; // the store's
        Vec3* spill_force;
        Vec3* spill_torque;
        std::size_t spill_lo;
        std::size_t own_begin; // partners in [own_begin, own_begin + own_count): the store
        std::size_t own_count;
        const params* param_table;
        const double* range_table;
        std::size_t types;
        double dt;
        Bnd boundary;
    };

    // The hot loop: rows [row_begin, row_end) of the half list. With one block everything goes
    // straight into the store; with more, each particle's entry in the store is written by its
    // own block only (no data race, and it stays on that block's core), the rest is spilled.
    template <ForcePass P, class Observer>
    ASPERITY_FLATTEN void run_block(std::size_t b, Observer& observer) {
        Block& block = blocks_[b];
        const bool single = blocks_.size() == 1;
        for (const std::uint32_t j : block.foreign) {
            block.force[j - block.spill_lo] = Vec3::Zero();
            block.torque[j - block.spill_lo] = Vec3::Zero();
        }
        const HalfPairList& list = neighbours_.pairs();
        const Kernel kernel{list.offsets.data(),
                            list.partners.data(),
                            static_cast<std::uint32_t>(std::max<std::size_t>(list.size(), 1) - 1),
                            history_.states().data(),
                            history_.active().data(),
                            particles_.positions().data(),
                            particles_.velocities().data(),
                            particles_.angular_velocities().data(),
                            particles_.radii().data(),
                            particles_.masses().data(),
                            particles_.inverse_masses().data(),
                            particles_.types().data(),
                            particles_.forces().data(),
                            particles_.torques().data(),
                            block.force.data(),
                            block.torque.data(),
                            block.spill_lo,
                            single ? 0 : block.row_begin,
                            single ? particles_.total_count() : block.row_end - block.row_begin,
                            &params_(0, 0),
                            cutoff_.range_row(0),
                            params_.type_count(),
                            config_.time_step,
                            boundary_};
        StepEnergy energy;
        Worst worst;
        WallPart& walls = wall_parts_[b];
        WallSweep sweep = start_wall_sweep<P>(b, walls, observer);
        sift_block<P>(kernel, block.row_begin, block.row_end, energy, worst, sweep, walls,
                      observer);
        block.energy = energy;
        block.worst = worst;
    }

    // A partner's data is wherever the spatial order put it, and beyond a few thousand
    // particles mostly not in L1/L2, where no hardware prefetcher can guess it: requested this
    // many pairs ahead (across row ends), its lines arrive while the pairs before it are
    // computed. 8 beat 4 and 16; the 8-byte arrays (radius, 1/m) hold 8 particles per line and
    // gain nothing (docs/engine-core.md, Performance).
    static constexpr std::uint32_t prefetch_distance = 8;
    // History slots are requested this many listed pairs ahead (~1.5 kB): 64 and 192 gained
    // +4.5 and +3.7 % at 275 400 (best of four interleaved runs), nothing measurable at 3 400.
    static constexpr std::uint32_t state_prefetch_distance = 64;
    // Listed pairs sifted at a time by sift_block: ~60 in range, i.e. ~8 lane groups per chunk
    // with one short group (128 beat 64 in two A/B pairs with lanes, +3 and +8 % at 30 600).
    static constexpr std::uint32_t sift_chunk = 128;
    [[gnu::always_inline]] static void prefetch_partner(const Kernel& c, std::uint32_t j) noexcept {
        __builtin_prefetch(c.x + j);
        __builtin_prefetch(c.v + j);
        __builtin_prefetch(c.w + j);
        __builtin_prefetch(c.force + j, 1);
        __builtin_prefetch(c.torque + j, 1);
    }

    // One listed pair within interaction range, found by sift_block.
    struct Near {
        std::uint32_t k; // index into the list
        std::uint32_t i; // row
        Vec3 branch;     // x_i - x_j, minimum image
    };

    // Where pass 1 of sift_block stands: the current row, where it ends in the list, and
    // whether its partners need the minimum image.
    struct SiftRow {
        std::uint32_t i, end_k;
        bool minimum_image;
    };
    // Pass 1 over the listed pairs [first, last): the pairs within range into `near`, their
    // count returned. Out of line, with its own registers: inlined into the pass-2 code, GCC
    // kept the kernel's pointers in stack slots, and with half of the code addresses that ASLR
    // picks the loop then ran 1.5x slower (docs/engine-core.md, Code placement).
    template <ForcePass P>
    [[gnu::noinline]] static std::uint32_t sift(const Kernel& c, std::uint32_t first,
                                                std::uint32_t last, double margin, SiftRow& row,
                                                Near* near) noexcept {
        std::uint32_t n = 0;
        std::uint32_t i = row.i, row_end_k = row.end_k;
        bool minimum_image = row.minimum_image;
        for (std::uint32_t k = first; k < last; ++k) {
            while (k == row_end_k) { // next non-empty row
                row_end_k = c.offsets[++i + 1];
                minimum_image = c.boundary.near_face(c.x[i], margin);
            }
            const std::uint32_t j = c.partners[k];
            prefetch_partner(c, c.partners[std::min(k + prefetch_distance, c.last_pair)]);
            // The history slots are read only for the pairs in range (pass 2): a sparse walk
            // the hardware prefetcher misses once the list no longer fits the cache.
            __builtin_prefetch(c.states + std::min(k + state_prefetch_distance, c.last_pair), 1);
            Vec3 branch = c.x[i] - c.x[j];
            if (minimum_image) // the same for the whole row: predicted
                branch = c.boundary.minimum_image(branch);
            // Row i's x, radius and type are re-read per pair (L1 hits): kept in locals
            // across rows they cost registers, 2-5 % slower in five A/B pairs.
            const double cut =
                c.radius[i] + c.radius[j] + c.range_table[c.type[i] * c.types + c.type[j]];
            const bool inside = branch.squaredNorm() < cut * cut;
            near[n] = {k, i, branch};
            n += inside;
            if constexpr (P.commit) {
                if (c.active[k] & !inside) { // left interaction range: drop the history
                    c.active[k] = 0;
                    c.states[k] = state{};
                }
            }
        }
        row = {i, row_end_k, minimum_image};
        return n;
    }

    // The rows [row_begin, row_end), in chunks of sift_chunk listed pairs, each in two passes.
    // Pass 1 finds the pairs within range without a branch on the outcome: whether a listed
    // partner touches is a coin toss the predictor loses, and a mispredicted branch there would
    // discard the overlapping work of the contacts after it. Pass 2 evaluates the pairs found,
    // across row ends, with no unpredictable branch between one contact and the next.
    template <ForcePass P, class Observer>
    ASPERITY_HOT_INLINE void sift_block(const Kernel& c, std::size_t row_begin, std::size_t row_end,
                                        StepEnergy& energy, Worst& worst, WallSweep& sweep,
                                        WallPart& walls, Observer& observer) {
        const double margin = image_margin();
        const std::uint32_t pairs_end = c.offsets[row_end];
        const auto i = static_cast<std::uint32_t>(row_begin);
        // An empty block (more threads than rows) may begin at the end of the store.
        SiftRow row{i, row_begin < row_end ? c.offsets[i + 1] : pairs_end,
                    row_begin < row_end && c.boundary.near_face(c.x[i], margin)};
        std::array<Near, sift_chunk> near;
        for (std::uint32_t first = c.offsets[row_begin]; first < pairs_end; first += sift_chunk) {
            const std::uint32_t last = std::min(first + sift_chunk, pairs_end);
            const std::uint32_t n = sift<P>(c, first, last, margin, row, near.data());
            if constexpr (Model::lane_parallel) {
                for (std::uint32_t m = 0; m < n; m += lanes::width)
                    lane_group<P>(c, near.data() + m, std::min<std::uint32_t>(lanes::width, n - m),
                                  energy, worst, observer);
            } else {
                for (std::uint32_t m = 0; m < n; ++m)
                    pair<P>(c, near[m], energy, worst, observer);
            }
            if (row.i > sweep.due) // the rows below row.i are done
                advance_walls<P>(sweep, row.i, walls, observer);
        }
        advance_walls<P>(sweep, sweep.end, walls, observer);
    }

    // Up to lanes::width pairs found by sift_block, evaluated side by side (core/lanes.hpp)
    // when they share a type pair, else one by one; the results are applied in list order, so
    // they are those of pair() bit for bit. A short group repeats its last pair in the spare
    // lanes and ignores them.
    template <ForcePass P, class Observer>
    ASPERITY_HOT_INLINE void lane_group(const Kernel& c, const Near* near, std::uint32_t count,
                                        StepEnergy& energy, Worst& worst, Observer& observer) {
        using lanes::Real;
        constexpr std::size_t W = lanes::width;
        std::array<std::uint32_t, W> i, j, k;
        for (std::size_t l = 0; l < W; ++l) {
            const Near& e = near[std::min<std::size_t>(l, count - 1)];
            i[l] = e.i;
            k[l] = e.k;
            j[l] = c.partners[e.k];
        }
        const std::size_t type_pair = c.type[i[0]] * c.types + c.type[j[0]];
        if (c.types > 1) {
            bool same = true;
            for (std::size_t l = 1; l < count; ++l)
                same &= c.type[i[l]] * c.types + c.type[j[l]] == type_pair;
            if (!same) {
                for (std::uint32_t m = 0; m < count; ++m)
                    pair<P>(c, near[m], energy, worst, observer);
                return;
            }
        }
        const auto lane = [](auto f) { return Real([&](auto l) { return f(std::size_t(l)); }); };
        const auto vec = [&](const Vec3* a, const auto& index) {
            return lanes::Vec{lane([&](std::size_t l) { return a[index[l]].x(); }),
                              lane([&](std::size_t l) { return a[index[l]].y(); }),
                              lane([&](std::size_t l) { return a[index[l]].z(); })};
        };
        const auto body = [&](const auto& index) {
            return BodyStateT<Real>{lanes::Vec{}, vec(c.v, index), vec(c.w, index),
                                    lane([&](std::size_t l) { return c.radius[index[l]]; }),
                                    Real(0.0)};
        };
        const lanes::Vec branch{lane([&](std::size_t l) {
                                    return near[std::min<std::size_t>(l, count - 1)].branch.x();
                                }),
                                lane([&](std::size_t l) {
                                    return near[std::min<std::size_t>(l, count - 1)].branch.y();
                                }),
                                lane([&](std::size_t l) {
                                    return near[std::min<std::size_t>(l, count - 1)].branch.z();
                                })};
        ContactGeometryT<Real> g = sphere_sphere(branch, body(i), body(j), c.dt);
        // Wall particles (inverse mass 0) are infinitely massive: m* = m of the other.
        g.effective_mass = 1.0 / (lane([&](std::size_t l) { return c.inverse_mass[i[l]]; }) +
                                  lane([&](std::size_t l) { return c.inverse_mass[j[l]]; }));
        // A committing pass updates the histories in place (a spare lane rewrites its pair's
        // slot with the same values); otherwise the law works on copies.
        std::array<state, P.commit ? 1 : W> copies;
        lanes::StateRefs<state> refs;
        for (std::size_t l = 0; l < W; ++l) {
            if constexpr (P.commit) {
                refs[l] = c.states + k[l];
            } else {
                copies[l] = c.states[k[l]];
                refs[l] = &copies[l];
            }
        }
        const auto r = Model::evaluate(c.param_table[type_pair], g, refs);
        for (std::uint32_t l = 0; l < count; ++l) {
            const bool active = r.active[l];
            if constexpr (P.commit) {
                if (!active)
                    c.states[k[l]] = state{};
                c.active[k[l]] = active ? 1 : 0;
            }
            if (!active)
                continue;
            apply<P>(c, i[l], j[l],
                     {lanes::at(r.force_i, l), lanes::at(r.torque_i, l), lanes::at(r.torque_j, l),
                      g.overlap[l], r.elastic_energy[l], r.damping_power[l],
                      r.friction_dissipated[l]},
                     energy, worst);
            if constexpr (observes_contacts<Observer>)
                observer.on_contact(ContactRecord<result>{particles_.id(static_cast<Index>(i[l])),
                                                          particles_.id(j[l]), -1, at(g, l),
                                                          at(r, l, *refs[l])});
        }
    }

    // What one active pair adds to its particles and the step's sums.
    struct PairEffect {
        Vec3 force_i, torque_i, torque_j;
        double overlap, elastic_energy, damping_power, friction_dissipated;
    };
    // Adds it: forces and torques (j's to the store or the spill), energies, worst overlap.
    template <ForcePass P>
    ASPERITY_HOT_INLINE void apply(const Kernel& c, std::uint32_t i, std::uint32_t j,
                                   const PairEffect& e, StepEnergy& energy, Worst& worst) {
        const bool own = j - c.own_begin < c.own_count; // (unsigned: j >= own_begin too)
        c.force[i] += e.force_i;
        (own ? c.force[j] : c.spill_force[j - c.spill_lo]) -= e.force_i;
        c.torque[i] += e.torque_i;
        (own ? c.torque[j] : c.spill_torque[j - c.spill_lo]) += e.torque_j;
        if constexpr (P.energy) {
            energy.elastic += e.elastic_energy;
            energy.damping_power += e.damping_power;
            energy.friction_dissipated += e.friction_dissipated;
        }
        // The division only when the record may be beaten (rare after a few pairs).
        const double r_min = std::min(c.radius[i], c.radius[j]);
        if (e.overlap > worst.ratio * r_min)
            worst = {e.overlap / r_min, static_cast<Index>(i), j, -1};
    }

    // One pair within range: evaluate, commit the history, add the forces.
    template <ForcePass P, class Observer>
    ASPERITY_HOT_INLINE void pair(const Kernel& c, const Near& near, StepEnergy& energy,
                                  Worst& worst, Observer& observer) {
        const std::uint32_t i = near.i, k = near.k, j = c.partners[k];
        const double r_i = c.radius[i], r_j = c.radius[j];
        const BodyState body_i{c.x[i], c.v[i], c.w[i], r_i, c.mass[i]};
        const BodyState body_j{c.x[j], c.v[j], c.w[j], r_j, c.mass[j]};
        ContactGeometry g = sphere_sphere(near.branch, body_i, body_j, c.dt);
        // Wall particles (inverse mass 0) are infinitely massive: m* = m of the other.
        g.effective_mass = 1.0 / (c.inverse_mass[i] + c.inverse_mass[j]);
        const result r =
            Model::evaluate(c.param_table[c.type[i] * c.types + c.type[j]], g, c.states[k]);
        if constexpr (P.commit) {
            c.states[k] = r.state;
            c.active[k] = r.active ? 1 : 0;
        }
        if (!r.active)
            return;
        apply<P>(c, i, j,
                 {r.force_i, r.torque_i, r.torque_j, g.overlap, r.elastic_energy, r.damping_power,
                  r.friction_dissipated},
                 energy, worst);
        if constexpr (observes_contacts<Observer>)
            observer.on_contact(ContactRecord<result>{particles_.id(static_cast<Index>(i)),
                                                      particles_.id(j), -1, g, r});
    }

    // Analytic walls. Each force block meets the walls for its own particles (its rows, the
    // last block to the end of the store: the integrator's parts), a particle right after the
    // rows up to it have been swept, while its data are still in cache — a pass of its own
    // after the pair sweep found them back in memory (8 % of the step at 275 400). Each block
    // sums its own wall loads, energies and worst overlap and queues its history commits, and
    // the blocks are merged in order: the result depends on the partition only, not on the
    // schedule, and an observed step (blocks one after the other) matches an unobserved one. A
    // committing step then drops the wall contacts it did not see: a wall reports only the
    // points within reach, so a contact that left it is never reported inactive.
    void prepare_surface_walls() {
        wall_parts_.resize(blocks_.size());
        if constexpr (has_surface_walls) {
            refresh_wall_candidates();
            wall_history_.follow(particles_);
        }
    }

    template <ForcePass P, class Observer>
    WallSweep start_wall_sweep(std::size_t b, WallPart& part, Observer& observer) {
        part.commits.clear(); // keeps its capacity
        part.loads = {};
        part.energy = {};
        part.worst = {};
        const std::size_t n = particles_.owned_count();
        const std::size_t end = b + 1 == blocks_.size() ? n : std::min(blocks_[b].row_end, n);
        const auto begin = static_cast<Index>(std::min(blocks_[b].row_begin, end));
        WallSweep sweep;
        sweep.end = static_cast<Index>(end);
        for (std::size_t k = 0; k < wall_count; ++k) {
            WallCursor& cursor = sweep.walls[k];
            cursor.history = wall_history_.reader(static_cast<std::uint32_t>(k), begin);
            cursor.scan = begin;
            const WallCandidates& c = wall_candidates_[k];
            cursor.listed = c.valid;
            if (c.valid) {
                cursor.next =
                    c.near.data() +
                    (std::lower_bound(c.near.begin(), c.near.end(), begin) - c.near.begin());
                cursor.end = c.near.data() + c.near.size();
            }
        }
        advance_walls<P>(sweep, begin, part, observer); // visits nothing: sets `due`
        return sweep;
    }

    // The wall contacts of the sweep's particles below `upto` not yet visited. Out of line:
    // called about once per 20 rows, it keeps the wall law out of the pair loop's registers.
    template <ForcePass P, class Observer>
    [[gnu::noinline]] void advance_walls(WallSweep& sweep, Index upto, WallPart& part,
                                         Observer& observer) {
        upto = std::min(upto, sweep.end);
        Index due = std::numeric_limits<Index>::max();
        std::int32_t k = 0;
        std::apply(
            [&](const auto&... walls) {
                (
                    [&](const auto& wall) {
                        if constexpr (SurfaceWall<std::decay_t<decltype(wall)>>) {
                            WallCursor& c = sweep.walls[static_cast<std::size_t>(k)];
                            if (c.listed) {
                                for (; c.next != c.end && *c.next < upto; ++c.next) {
                                    prefetch_wall_particle(c.end - c.next > wall_prefetch_distance
                                                               ? c.next[wall_prefetch_distance]
                                                               : *c.next);
                                    visit_wall<P>(wall, k, *c.next, c.history, part, observer);
                                }
                                if (c.next != c.end && *c.next < sweep.end)
                                    due = std::min(due, *c.next);
                            } else {
                                for (; c.scan < upto; ++c.scan) {
                                    prefetch_wall_particle(c.scan + wall_prefetch_distance);
                                    visit_wall<P>(wall, k, c.scan, c.history, part, observer);
                                }
                                if (c.scan < sweep.end)
                                    due = std::min(due, c.scan);
                            }
                        }
                        ++k;
                    }(walls),
                    ...);
            },
            walls_);
        sweep.due = due;
    }

    // The arrays a wall contact reads that the pair loop does not (so cold at 275 400), for a
    // particle this many visits ahead.
    static constexpr std::ptrdiff_t wall_prefetch_distance = 8;
    void prefetch_wall_particle(std::size_t i) const noexcept {
        if (i < particles_.owned_count()) {
            __builtin_prefetch(particles_.masses().data() + i);
            __builtin_prefetch(particles_.motions().data() + i);
        }
    }

    // Particle i against analytic wall k: forces into the store, everything shared into `part`.
    template <ForcePass P, class W, class Observer>
    void visit_wall(const W& wall, std::int32_t k, Index i,
                    typename WallContactHistory<state>::Reader& history, WallPart& part,
                    Observer& observer) {
        if (!particles_.is_free(i))
            return;
        WallLoad& load = part.loads[static_cast<std::size_t>(k)];
        const std::uint32_t t_w = wall.type();
        const double r_i = particles_.radius(i);
        const std::uint32_t t_i = particles_.type(i);
        const Vec3& x_i = particles_.position(i);
        const Vec3 centre = wall.torque_centre();
        wall.for_each_contact(x_i, r_i + cutoff_.range(t_i, t_w), [&](const WallContactPoint& c) {
            const BodyState body{x_i, particles_.velocity(i), particles_.angular_velocity(i), r_i,
                                 particles_.mass(i)};
            const ContactGeometry g =
                sphere_wall(body, c.point, c.velocity, c.angular_velocity, config_.time_step);
            const result r = Model::evaluate(params_(t_i, t_w), g, history.get(i, c.key));
            if (!r.active)
                return;
            if constexpr (P.commit)
                part.commits.push_back({static_cast<std::uint32_t>(k), c.key, i, r.state});
            particles_.force(i) += r.force_i;
            particles_.torque(i) += r.torque_i;
            load.force -= r.force_i;
            load.torque += (c.point - centre).cross(-r.force_i) + r.torque_j;
            part.energy.elastic += r.elastic_energy;
            part.energy.damping_power += r.damping_power;
            part.energy.friction_dissipated += r.friction_dissipated;
            const double ratio = g.overlap / r_i;
            if (ratio > part.worst.ratio)
                part.worst = {ratio, i, i, k};
            if constexpr (observes_contacts<Observer>)
                observer.on_contact(
                    ContactRecord<result>{particles_.id(i), ParticleStore::invalid_id, k, g, r});
        });
    }

    // After the blocks: the blocks' wall loads, energies, worst overlaps and history commits,
    // in block order (particle walls' entries are measured afterwards: measure_particle_walls).
    template <ForcePass P>
    void merge_surface_walls() {
        if constexpr (has_surface_walls) {
            wall_loads_ = {};
            for (const WallPart& w : wall_parts_) {
                for (std::size_t k = 0; k < wall_count; ++k) {
                    wall_loads_[k].force += w.loads[k].force;
                    wall_loads_[k].torque += w.loads[k].torque;
                }
                energy_ += w.energy;
                if (w.worst.ratio > worst_.ratio)
                    worst_ = w.worst;
                if constexpr (P.commit)
                    for (const WallCommit& c : w.commits)
                        wall_history_.commit({particles_.id(c.index), c.wall, c.key}, c.index,
                                             c.next);
            }
            if constexpr (P.commit)
                wall_history_.finish_step();
        }
    }

    // Candidates of wall contact: the free particles within reach + 1.5 skin of a
    // BoundedApproachWall when the list is made. Every particle stays within skin / 2 of where
    // it was at the last neighbour build (NeighbourStructure::skin), so within skin of where it
    // was when the list was made (at or after that build); the list is made again at every
    // neighbour build and once the wall may have come skin / 2 closer. So a particle off the
    // list is farther from the wall than its reach: the contacts, and so the results, are
    // those of a scan of every particle. Walls without the bound, and structures without a
    // skin (rebuilt every step), are scanned.
    void refresh_wall_candidates() {
        const double skin = neighbours_.skin();
        if (!(skin > 0.0))
            return;
        std::size_t k = 0;
        std::apply(
            [&](const auto&... walls) {
                (
                    [&](const auto& wall) {
                        using W = std::decay_t<decltype(wall)>;
                        if constexpr (BoundedApproachWall<W>) {
                            WallCandidates& c = wall_candidates_[k];
                            if (!c.valid || wall.approach_bound(
                                                std::abs(wall_time_ - c.wall_time)) > 0.5 * skin)
                                find_wall_candidates(wall, 1.5 * skin, c);
                        }
                        ++k;
                    }(walls),
                    ...);
            },
            walls_);
    }

    void forget_wall_candidates() noexcept {
        for (WallCandidates& c : wall_candidates_)
            c.valid = false;
    }

    template <class W>
    void find_wall_candidates(const W& wall, double margin, WallCandidates& c) {
        c.near.clear();
        for (Index i = 0; i < particles_.owned_count(); ++i)
            if (particles_.is_free(i) && wall_points_near(wall, i, margin) > 0)
                c.near.push_back(i);
        c.wall_time = wall_time_;
        c.valid = true;
    }

    // The points of the wall within interaction range + margin [m] of particle i.
    template <class W>
    [[nodiscard]] std::size_t wall_points_near(const W& wall, Index i, double margin) const {
        std::size_t count = 0;
        wall.for_each_contact(particles_.position(i),
                              particles_.radius(i) +
                                  cutoff_.range(particles_.type(i), wall.type()) + margin,
                              [&](const WallContactPoint&) { ++count; });
        return count;
    }

    void measure_particle_walls() {
        std::size_t k = 0;
        std::apply(
            [&](auto&... w) {
                (
                    [&](auto& wall) {
                        if constexpr (ParticleWall<std::decay_t<decltype(wall)>>)
                            wall_loads_[k] = wall.measure(particles_);
                        ++k;
                    }(w),
                    ...);
            },
            walls_);
    }

    // A non-finite velocity or force shows in the positions one step later; the sum costs one
    // add per coordinate. Summed over parts() on their own threads (advance_velocities): read by
    // another core, the positions would be fetched back by the core that drifts them (one
    // thread's drift took twice as long).
    void check_finite() {
        const auto x = particles_.positions();
        const auto v = particles_.velocities();
        if (std::ranges::all_of(part_sums_, [](double s) { return std::isfinite(s); }))
            return;
        for (Index i = 0; i < particles_.owned_count(); ++i)
            if (!x[i].allFinite() || !v[i].allFinite()) {
                std::ostringstream why;
                why << "non-finite position or velocity of particle id " << particles_.id(i)
                    << " (index " << i << ")";
                throw SimulationUnstable(instability_message(why.str()));
            }
    }

    [[nodiscard]] std::string overlap_description() const {
        std::ostringstream why;
        why << "overlap / radius of particle id " << particles_.id(worst_.i);
        if (worst_.wall >= 0)
            why << " and wall " << worst_.wall;
        else
            why << " and particle id " << particles_.id(worst_.j);
        return why.str();
    }
    [[nodiscard]] std::string instability_message(const std::string& what) const {
        std::ostringstream m;
        m.precision(10);
        m << "asperity: simulation unstable at step " << steps_ << ", t = " << time_
          << " s: " << what;
        if (worst_.ratio > config_.max_overlap_fraction)
            m << " = " << worst_.ratio << " > max_overlap_fraction "
              << config_.max_overlap_fraction;
        m << "; reduce the time step (dt = " << config_.time_step
          << " s) or check stiffness and initial overlaps";
        return m.str();
    }

    ParticleStore particles_;
    TypePairTable<params> params_;
    SimulationConfig config_;
    Bnd boundary_;
    Neighbours neighbours_;
    [[no_unique_address]] Integ integrator_{};
    std::tuple<Walls...> walls_;
    PairCutoff cutoff_;
    ContactHistory<state> history_;
    WallContactHistory<state> wall_history_;
    std::vector<Block> blocks_;
    std::vector<std::size_t> parts_{0, 0}; // block boundaries (parts())
    std::vector<double> part_sums_;        // the NaN guard's, one per part
    std::vector<std::uint8_t> part_moved_; // the displacement check's, one per part
    bool drift_outdated_ = false;          // the displacement check's: a rebuild is due anyway
    std::vector<double> row_cost_;         // partition_blocks's estimate per row
    std::vector<WallPart> wall_parts_;
    std::array<WallCandidates, wall_count> wall_candidates_;
    double wall_time_ = 0.0;        // time the walls were last moved to [s]
    std::vector<Index> prescribed_; // wall-group members, wrapped every step
    std::array<WallLoad, wall_count> wall_loads_{};
    StepEnergy energy_;
    Worst worst_;
    double time_ = 0.0;
    std::uint64_t steps_ = 0;
    std::uint64_t bound_layout_ = 0;
    std::uint64_t rebuilds_ = 0;
    bool force_rebuild_ = true;
};

} // namespace asperity::dem
