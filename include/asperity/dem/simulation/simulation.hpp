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
//   5. integrator.advance_velocities; time += dt; instability guard; after a rebuild, the
//      lost-particle guard (detail/guards.hpp)
// With threads, 2 to 5 run in one parallel region when no rebuild is due and no observer
// takes part (advance), else 4 and 5 do.
// Contact histories are evaluated with the old state and committed once per step.
// The pieces it delegates to: detail/pair_kernel.hpp (the pair loop over one force block),
// detail/force_blocks.hpp (the blocks and their partition), detail/wall_pass.hpp (the walls,
// their history and loads), detail/validation.hpp (set-up checks and error text),
// detail/guards.hpp (instability, lost particles, initial overlaps).
#include "asperity/core/error.hpp"
#include "asperity/core/inline.hpp"
#include "asperity/core/parallel.hpp"
#include "asperity/core/type_pair_table.hpp"
#include "asperity/dem/boundary/concepts.hpp"
#include "asperity/dem/history/contact_history.hpp"
#include "asperity/dem/history/wall_contact_history.hpp"
#include "asperity/dem/integrate/concepts.hpp"
#include "asperity/dem/neighbour/concepts.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/particles/spatial_order.hpp"
#include "asperity/dem/simulation/concepts.hpp"
#include "asperity/dem/simulation/detail/force_blocks.hpp"
#include "asperity/dem/simulation/detail/force_pass.hpp"
#include "asperity/dem/simulation/detail/guards.hpp"
#include "asperity/dem/simulation/detail/pair_kernel.hpp"
#include "asperity/dem/simulation/detail/part_passes.hpp"
#include "asperity/dem/simulation/detail/validation.hpp"
#include "asperity/dem/simulation/detail/wall_pass.hpp"
#include "asperity/dem/simulation/simulation_config.hpp"
#include "asperity/dem/simulation/step_energy.hpp"
#include "asperity/dem/wall/concepts.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace asperity::dem {

template <ContactModel Model, NeighbourStructure Neighbours, Integrator Integrator,
          Boundary Boundary, Wall... Walls>
class Simulation {
    using ForcePass = detail::ForcePass;
    using WallPass = detail::WallPass<Model, Walls...>;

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
    /// a start with an overlap beyond max_overlap_fraction or a free particle outside the box
    /// on an axis that is not periodic (config.lost_particles).
    Simulation(ParticleStore particles, TypePairTable<params> pair_params,
               const SimulationConfig& config, Boundary boundary = Boundary{},
               Neighbours neighbours = Neighbours{}, Walls... walls)
        : particles_(std::move(particles)), params_(std::move(pair_params)), config_(config),
          boundary_(std::move(boundary)), neighbours_(std::move(neighbours)),
          walls_(std::move(walls)...), cutoff_(validate_and_cutoff()), region_(boundary_) {
        detail::check_time_step(config_);
        region_.refuse_outside(particles_);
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
        const std::uint64_t rebuilds = rebuilds_;
        if (particles_.layout_version() != bound_layout_)
            initial_forces();
        const double t = time_ + Integrator::force_time_fraction * dt; // when forces are evaluated
        // The walls first (their motion depends on the last loads, not on the free particles),
        // so the displacement check can ride along with the drift.
        walls_.move(particles_, t, dt, config_.gravity);
        walls_.wrap_prescribed(particles_, boundary_);
        if (config_.track_energy)
            advance<ForcePass{.commit = true, .energy = true, .kick = true}>(observer, t, dt);
        else
            advance<ForcePass{.commit = true, .energy = false, .kick = true}>(observer, t, dt);
        time_ += dt;
        ++steps_;
        detail::check_sound(passes_, particles_, config_, neighbours_.skin(), steps_, time_,
                            worst_);
        if (rebuilds_ != rebuilds) // positions were wrapped: the lost-particle check
            region_.handle_lost(particles_, config_.lost_particles, steps_, time_);
    }

    /// Recomputes forces, torques, wall loads and contact energies for the current positions
    /// and velocities without advancing time or committing contact history (repeatable: for
    /// benchmarks of the force loop, and after editing particles by hand).
    void refresh_forces() {
        update_neighbours();
        walls_.forget_candidates(); // the walls may have been moved by hand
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
    [[nodiscard]] const Boundary& boundary() const noexcept { return boundary_; }
    [[nodiscard]] const Neighbours& neighbours() const noexcept { return neighbours_; }
    [[nodiscard]] const Integrator& integrator() const noexcept { return integrator_; }
    [[nodiscard]] const TypePairTable<params>& pair_params() const noexcept { return params_; }
    [[nodiscard]] const PairCutoff& cutoff() const noexcept { return cutoff_; }
    [[nodiscard]] const ContactHistory<state>& pair_history() const noexcept { return history_; }
    [[nodiscard]] const WallContactHistory<state>& wall_history() const noexcept {
        return walls_.history();
    }
    /// Free particles removed for leaving the box (LostParticles::remove).
    [[nodiscard]] std::uint64_t lost_count() const noexcept { return region_.removed(); }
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
        particles_.reorder(detail::saved_order(particles_, ids, build_positions.size()));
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
        walls_.loads() = loads;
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
        walls_.history().restore(walls, particles_);
        return installed;
    }

    /// Wall number k of the pack, and the pack (a std::tuple, for for_each_wall).
    template <std::size_t K>
    [[nodiscard]] auto& wall() noexcept {
        return std::get<K>(walls_.walls());
    }
    template <std::size_t K>
    [[nodiscard]] const auto& wall() const noexcept {
        return std::get<K>(walls_.walls());
    }
    [[nodiscard]] std::tuple<Walls...>& walls() noexcept { return walls_.walls(); }
    [[nodiscard]] const std::tuple<Walls...>& walls() const noexcept { return walls_.walls(); }
    /// Force and torque the free particles exerted on wall k at the last force evaluation.
    [[nodiscard]] const WallLoad& wall_load(std::size_t k) const { return walls_.loads().at(k); }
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
        if constexpr (MemoryReportingStructure<Neighbours>)
            b += neighbours_.bytes() - neighbours_.pairs().bytes();
        return b + blocks_.bytes();
    }

private:
    template <class Observer>
    static constexpr bool observes_contacts = ContactObserver<Observer, result>;
    template <class Observer>
    static constexpr bool adds_forces = ForceAddingObserver<Observer>;

    // ---- set-up ----------------------------------------------------------------------------
    PairCutoff validate_and_cutoff() const {
        detail::validate_config(config_, particles_);
        return detail::pair_cutoff<Model>(
            particles_, params_,
            [&](std::vector<char>& wall_type) { walls_.mark_types(wall_type); }, neighbours_.skin(),
            boundary_);
    }

    // Forces at the current time without committing history (the first step of a Verlet
    // integrator needs F(t0)); a bad start is InvalidParameter, not SimulationUnstable.
    void initial_forces() {
        bind_walls();
        walls_.move(particles_, time_, 0.0, config_.gravity);
        force_rebuild_ = true;
        update_neighbours();
        NoObserver none;
        compute_forces<ForcePass{.commit = false, .energy = true}>(none, time_);
        detail::check_initial_overlap(particles_, worst_, config_);
    }

    void bind_walls() {
        walls_.bind(particles_);
        bound_layout_ = particles_.layout_version();
    }

    // ---- 2. and 5. positions and velocities: the integrator's passes over parts() -----------
    using Passes = detail::PartPasses<Integrator, Neighbours, Boundary>;
    static constexpr bool checks_on_parts = Passes::checks_on_parts;
    static constexpr bool kicks_on_parts = Passes::kicks_on_parts;
    [[nodiscard]] typename Passes::On on_parts() noexcept {
        return {integrator_, particles_, neighbours_, boundary_, parts()};
    }
    // Thread t's particles are [parts()[t], parts()[t + 1]): the rows of force block t.
    [[nodiscard]] parallel::Parts parts() const noexcept { return blocks_.parts(); }
    void advance_velocities(double dt) { passes_.advance_velocities(on_parts(), dt); }

    // ---- 3. neighbours -------------------------------------------------------------------------
    // Free particles are wrapped into the periodic box at every neighbour rebuild (between
    // rebuilds they stay within skin / 2 of it); wall-group members, whose positions the groups
    // recompute from their reference, every step.
    void update_neighbours() {
        walls_.wrap_prescribed(particles_, boundary_);
        update_neighbours(Passes::needs_rebuild(on_parts()));
    }
    void update_neighbours(bool due) {
        if (!force_rebuild_ && !due)
            return;
        force_rebuild_ = false;
        auto x = particles_.positions();
        for (std::size_t i = 0; i < particles_.owned_count(); ++i)
            boundary_.wrap(x[i]);
        history_.detach(neighbours_.pairs(), particles_);
        const std::uint64_t builds = rebuilds_++;
        if (config_.sort_interval > 0 && builds % config_.sort_interval == 0) {
            sort_in_layers(particles_, boundary_, cutoff_.max_radius(), config_.layer_particles);
            bind_walls();
        }
        build_neighbours();
        history_.attach(neighbours_.pairs(), particles_);
        partition_blocks();
    }

    // A structure that can split its build over threads gets them (its list does not depend
    // on it).
    void build_neighbours() {
        walls_.forget_candidates();
        if constexpr (ThreadBuildingStructure<Neighbours, Boundary>)
            neighbours_.build(particles_, boundary_, cutoff_, config_.threads);
        else
            neighbours_.build(particles_, boundary_, cutoff_);
    }
    void partition_blocks() {
        blocks_.partition(neighbours_.pairs(), particles_, boundary_, cutoff_, neighbours_.skin(),
                          config_.threads, [&](std::size_t i) {
                              return walls_.surface_contacts(particles_, cutoff_, i);
                          });
        passes_.repartition(config_.threads);
    }

    // ---- 4. forces -----------------------------------------------------------------------------
    // Whether the velocities can be advanced on the force region's threads, each kicking the
    // particles it has just reduced: nothing may come between (an observer's add_forces).
    template <ForcePass P, class Observer>
    static constexpr bool kick_in_force_pass = (P.kick && kicks_on_parts) && !adds_forces<Observer>;
    // Whether a whole step, drift to kick, can run in one parallel region.
    template <class Observer>
    static constexpr bool
        one_region_steps = (parallel::has_openmp && checks_on_parts) && kicks_on_parts &&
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
                prepare_walls();
                passes_.start_drift(on_parts());
                bool rebuild = false;
                parallel::run_on_threads(blocks_.size(), [&] {
                    passes_.drift_parts(on_parts(), dt);
                    ASPERITY_OMP_BARRIER
                    // The same answer on every thread: all parts are done and nothing writes.
                    const bool out = passes_.drifted_out(on_parts());
                    if (!out)
                        force_pass<P>(observer);
                    if (parallel::thread_number() == 0)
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
        update_neighbours(passes_.advance_positions(on_parts(), dt));
        compute_forces<P>(observer, t);
    }

    template <ForcePass P, class Observer>
    void compute_forces(Observer& observer, double t) {
        const std::size_t n = particles_.owned_count();
        const std::size_t nb = blocks_.size();
        prepare_walls();
        const bool threaded = nb > 1 && !observes_contacts<Observer> && parallel::has_openmp;
        if (!threaded) {
            detail::reset_forces(particles_, config_.gravity, 0, n);
            for (std::size_t b = 0; b < nb; ++b)
                run_block<P>(b, observer);
            if (nb > 1)
                blocks_.reduce(particles_, 0, n);
        } else {
            // One parallel region per force evaluation: body forces, blocks, reduction, and
            // the velocities where kick_in_force_pass.
            parallel::run_on_threads(nb, [&] { force_pass<P>(observer); });
        }
        finish_forces<P>(observer, t, threaded);
    }
    void prepare_walls() {
        walls_.prepare(blocks_.size(), particles_, neighbours_.skin(), cutoff_);
    }

    // One thread's share of a force evaluation, inside a parallel region of blocks_.size()
    // threads: body forces, its blocks, the reduction of its particles, and their velocities
    // where kick_in_force_pass.
    template <ForcePass P, class Observer>
    void force_pass(Observer& observer) {
        const std::size_t n = particles_.owned_count();
        const std::size_t nb = blocks_.size();
        const parallel::Parts bounds = parts();
        const auto tc = static_cast<std::size_t>(parallel::thread_count());
        const auto tn = static_cast<std::size_t>(parallel::thread_number());
        // Thread tn resets and reduces the particles of its blocks.
        for (std::size_t b = tn; b < nb; b += tc)
            detail::reset_forces(particles_, config_.gravity, std::min(bounds[b], n),
                                 std::min(bounds[b + 1], n));
        // No barrier: block b writes the store's entries of its own rows only (the rest goes
        // to its spill buffers), which this thread has just reset.
        for (std::size_t b = tn; b < nb; b += tc)
            run_block<P>(b, observer);
        ASPERITY_OMP_BARRIER
        for (std::size_t b = tn; b < nb; b += tc)
            blocks_.reduce(particles_, std::min(bounds[b], n), std::min(bounds[b + 1], n));
        if constexpr (kick_in_force_pass<P, Observer>)
            advance_velocities(config_.time_step); // this thread's parts
    }

    // The serial end of a force evaluation; threaded: whether force_pass ran on threads (and
    // so has advanced the velocities where kick_in_force_pass).
    template <ForcePass P, class Observer>
    void finish_forces(Observer& observer, double t, bool threaded) {
        energy_ = StepEnergy{};
        worst_ = detail::Worst{};
        blocks_.sum(energy_, worst_);
        walls_.template merge<P>(particles_, energy_, worst_);
        walls_.measure_particle_walls(particles_);
        if constexpr (P.commit) {
            if (worst_.ratio > config_.max_overlap_fraction)
                throw SimulationUnstable(
                    detail::instability_message(detail::overlap_description(particles_, worst_),
                                                config_, steps_, time_, worst_));
        }
        if constexpr (adds_forces<Observer>)
            observer.add_forces(particles_, t);
        if constexpr (P.kick)
            if (!threaded || !kick_in_force_pass<P, Observer>)
                advance_velocities(config_.time_step);
    }

    // Force block b: its rows of the half list through the pair kernel, its particles' analytic
    // wall contacts as the sweep passes them. With one block everything goes straight into the
    // store; with more, each particle's entry in the store is written by its own block only (no
    // data race, and it stays on that block's core), the rest is spilled.
    template <ForcePass P, class Observer>
    ASPERITY_FLATTEN void run_block(std::size_t b, Observer& observer) {
        detail::Block& block = blocks_[b];
        const bool single = blocks_.size() == 1;
        block.clear_spill();
        const auto kernel =
            detail::pair_kernel<Model>(neighbours_.pairs(), history_, particles_, block, single,
                                       params_, cutoff_, config_.time_step, boundary_);
        StepEnergy energy;
        detail::Worst worst;
        // The block's own particles meet the walls: its rows, the last block's to the end.
        const typename WallPass::Inputs in{particles_, params_, cutoff_, config_.time_step};
        typename WallPass::Part& walls = walls_.part(b);
        typename WallPass::Sweep sweep = walls_.template start<P>(
            walls, block.row_begin,
            b + 1 == blocks_.size() ? particles_.owned_count() : block.row_end, in, observer);
        detail::sift_block<P>(
            kernel, block.row_begin, block.row_end,
            detail::image_margin(cutoff_, neighbours_.skin()), energy, worst, sweep,
            [&](Index upto) { walls_.template advance<P>(sweep, upto, walls, in, observer); },
            observer);
        block.energy = energy;
        block.worst = worst;
    }

    ParticleStore particles_;
    TypePairTable<params> params_;
    SimulationConfig config_;
    Boundary boundary_;
    Neighbours neighbours_;
    [[no_unique_address]] Integrator integrator_{};
    WallPass walls_;
    PairCutoff cutoff_;
    ContactHistory<state> history_;
    detail::ForceBlocks blocks_;
    Passes passes_;
    StepEnergy energy_;
    detail::Worst worst_;
    double time_ = 0.0;
    std::uint64_t steps_ = 0;
    std::uint64_t bound_layout_ = 0;
    std::uint64_t rebuilds_ = 0;
    detail::LostRegion region_; // the lost-particle guard, and its count
    bool force_rebuild_ = true;
};

} // namespace asperity::dem
