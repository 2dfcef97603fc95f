#pragma once
// The walls of a Simulation and everything they keep between steps: the pack (a tuple of
// Wall types), the analytic walls' contact history, their candidate lists and the loads of
// every wall. Analytic walls are met inside the force blocks: each block meets them for its
// own particles (its rows, the last block to the end of the store: the integrator's parts), a
// particle right after the rows up to it have been swept (advance, called by the pair sweep),
// while its data are still in cache. Each block sums its own wall loads, energies and worst
// overlap and queues its history commits, and the blocks are merged in order (merge): the
// result depends on the partition only, not on the schedule, and an observed step (blocks one
// after the other) matches an unobserved one. A committing step then drops the wall contacts
// it did not see: a wall reports only the points within reach, so a contact that left it is
// never reported inactive.
#include "asperity/core/error.hpp"
#include "asperity/core/type_pair_table.hpp"
#include "asperity/dem/contact/geometry.hpp"
#include "asperity/dem/history/wall_contact_history.hpp"
#include "asperity/dem/neighbour/pair_cutoff.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/simulation/concepts.hpp"
#include "asperity/dem/simulation/detail/force_pass.hpp"
#include "asperity/dem/simulation/step_energy.hpp"
#include "asperity/dem/wall/concepts.hpp"
#include "asperity/dem/wall/for_each_wall.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace asperity::dem::detail {

template <class Model, Wall... Walls>
class WallPass {
public:
    using state = typename Model::state;
    using result = typename Model::result;
    using params = typename Model::params;
    using Index = ParticleStore::Index;
    static constexpr std::size_t count = sizeof...(Walls);
    static constexpr bool has_surface_walls = (SurfaceWall<Walls> || ...);

    // What a wall contact reads besides the walls.
    struct Inputs {
        ParticleStore& particles;
        const TypePairTable<params>& params_table;
        const PairCutoff& cutoff;
        double time_step;
    };
    struct Commit { // an active wall contact's new state; the particle's id is looked up at
        std::uint32_t wall, key; // the merge (its array is cold during the sweep)
        Index index;
        state next;
    };
    struct Part { // one particle range (a force block's) of the analytic-wall pass
        std::vector<Commit> commits;
        std::array<WallLoad, count> loads{};
        StepEnergy energy;
        Worst worst;
    };
    // Where one part's pass over one analytic wall stands.
    struct Cursor {
        const Index* next = nullptr; // the candidates still to visit, if the wall keeps a list
        const Index* end = nullptr;
        Index scan = 0; // else every particle from here on
        bool listed = false;
        typename WallContactHistory<state>::Reader history;
    };
    // One force block's pass over the analytic walls for its particles, [.., end), advanced by
    // the block's pair sweep so that a particle meets the walls right after its row.
    struct Sweep {
        std::array<Cursor, count> walls;
        Index end = 0;
        Index due = 0; // no cursor has a particle left below this
    };

    explicit WallPass(Walls... walls) : walls_(std::move(walls)...) {}

    [[nodiscard]] std::tuple<Walls...>& walls() noexcept { return walls_; }
    [[nodiscard]] const std::tuple<Walls...>& walls() const noexcept { return walls_; }
    [[nodiscard]] const WallContactHistory<state>& history() const noexcept { return history_; }
    [[nodiscard]] WallContactHistory<state>& history() noexcept { return history_; }
    [[nodiscard]] std::array<WallLoad, count>& loads() noexcept { return loads_; }
    [[nodiscard]] const std::array<WallLoad, count>& loads() const noexcept { return loads_; }

    // Marks the types of the analytic walls in `wall_type` (one entry per type of the pair
    // table); a wall type outside it is InvalidParameter.
    void mark_types(std::vector<char>& wall_type) const {
        const std::size_t types = wall_type.size();
        for_each_wall(walls_, [&](const auto& wall, std::size_t) {
            if constexpr (SurfaceWall<std::decay_t<decltype(wall)>>) {
                if (wall.type() >= types)
                    throw InvalidParameter("wall type", wall.type(),
                                           "[0, " + std::to_string(types - 1) + "]");
                wall_type[wall.type()] = 1;
            }
        });
    }

    // Binds the wall groups to their particles and lists the prescribed ones (wrapped every
    // step: the groups recompute their positions from their reference).
    void bind(ParticleStore& particles) {
        for_each_wall(walls_, [&](auto& wall, std::size_t) {
            if constexpr (ParticleWall<std::decay_t<decltype(wall)>>)
                wall.bind(particles);
        });
        prescribed_.clear();
        for (Index i = 0; i < particles.owned_count(); ++i)
            if (particles.motion(i) == Motion::prescribed)
                prescribed_.push_back(i);
    }
    template <class Boundary>
    void wrap_prescribed(ParticleStore& particles, const Boundary& boundary) const noexcept {
        auto x = particles.positions();
        for (const Index i : prescribed_)
            boundary.wrap(x[i]);
    }

    // Every wall to time t; the wall groups from the loads of the last force evaluation.
    void move(ParticleStore& particles, double t, double dt, const Vec3& gravity) {
        time_ = t;
        for_each_wall(walls_, [&](auto& wall, std::size_t k) {
            if constexpr (ParticleWall<std::decay_t<decltype(wall)>>)
                wall.move_to(particles, t, dt, loads_[k], gravity);
            else
                wall.move_to(t);
        });
    }

    // Before the force blocks run: one part per block, the candidate lists up to date, the
    // history following the store's layout.
    void prepare(std::size_t blocks, const ParticleStore& particles, double skin,
                 const PairCutoff& cutoff) {
        parts_.resize(blocks);
        if constexpr (has_surface_walls) {
            refresh_candidates(particles, skin, cutoff);
            history_.follow(particles);
        }
    }
    [[nodiscard]] Part& part(std::size_t b) noexcept { return parts_[b]; }

    // Starts part `part`'s sweep over the owned particles in [first, last).
    template <ForcePass P, class Observer>
    Sweep start(Part& part, std::size_t first, std::size_t last, const Inputs& in,
                Observer& observer) {
        const std::size_t n = in.particles.owned_count();
        const auto end = static_cast<Index>(std::min(last, n));
        const auto begin = static_cast<Index>(std::min<std::size_t>(first, end));
        part.commits.clear(); // keeps its capacity
        part.loads = {};
        part.energy = {};
        part.worst = {};
        Sweep sweep;
        sweep.end = end;
        for (std::size_t k = 0; k < count; ++k) {
            Cursor& cursor = sweep.walls[k];
            cursor.history = history_.reader(static_cast<std::uint32_t>(k), begin);
            cursor.scan = begin;
            const Candidates& c = candidates_[k];
            cursor.listed = c.valid;
            if (c.valid) {
                cursor.next =
                    c.near.data() +
                    (std::lower_bound(c.near.begin(), c.near.end(), begin) - c.near.begin());
                cursor.end = c.near.data() + c.near.size();
            }
        }
        advance<P>(sweep, begin, part, in, observer); // visits nothing: sets `due`
        return sweep;
    }

    // The wall contacts of the sweep's particles below `upto` not yet visited. Out of line:
    // called about once per 20 rows, it keeps the wall law out of the pair loop's registers.
    template <ForcePass P, class Observer>
    [[gnu::noinline]] void advance(Sweep& sweep, Index upto, Part& part, const Inputs& in,
                                   Observer& observer) {
        upto = std::min(upto, sweep.end);
        Index due = std::numeric_limits<Index>::max();
        for_each_wall(walls_, [&](const auto& wall, std::size_t k) {
            if constexpr (SurfaceWall<std::decay_t<decltype(wall)>>) {
                Cursor& c = sweep.walls[k];
                const auto w = static_cast<std::int32_t>(k);
                if (c.listed) {
                    for (; c.next != c.end && *c.next < upto; ++c.next) {
                        prefetch_particle(in.particles, c.end - c.next > prefetch_distance
                                                            ? c.next[prefetch_distance]
                                                            : *c.next);
                        visit<P>(wall, w, *c.next, c.history, part, in, observer);
                    }
                    if (c.next != c.end && *c.next < sweep.end)
                        due = std::min(due, *c.next);
                } else {
                    for (; c.scan < upto; ++c.scan) {
                        prefetch_particle(in.particles, c.scan + prefetch_distance);
                        visit<P>(wall, w, c.scan, c.history, part, in, observer);
                    }
                    if (c.scan < sweep.end)
                        due = std::min(due, c.scan);
                }
            }
        });
        sweep.due = due;
    }

    // After the blocks: their wall loads, energies, worst overlaps and history commits, in
    // block order (the wall groups' loads are measured afterwards: measure_particle_walls).
    template <ForcePass P>
    void merge(const ParticleStore& particles, StepEnergy& energy, Worst& worst) {
        if constexpr (has_surface_walls) {
            loads_ = {};
            for (const Part& w : parts_) {
                for (std::size_t k = 0; k < count; ++k) {
                    loads_[k].force += w.loads[k].force;
                    loads_[k].torque += w.loads[k].torque;
                }
                energy += w.energy;
                if (w.worst.ratio > worst.ratio)
                    worst = w.worst;
                if constexpr (P.commit)
                    for (const Commit& c : w.commits)
                        history_.commit({particles.id(c.index), c.wall, c.key}, c.index, c.next);
            }
            if constexpr (P.commit)
                history_.finish_step();
        }
    }

    void measure_particle_walls(const ParticleStore& particles) {
        for_each_wall(walls_, [&](auto& wall, std::size_t k) {
            if constexpr (ParticleWall<std::decay_t<decltype(wall)>>)
                loads_[k] = wall.measure(particles);
        });
    }

    // The walls may have moved by hand, or the particles been rebuilt: scan until the next list.
    void forget_candidates() noexcept {
        for (Candidates& c : candidates_)
            c.valid = false;
    }

    // The points where particle i, if free, is within interaction range of a surface wall.
    [[nodiscard]] double surface_contacts(const ParticleStore& particles, const PairCutoff& cutoff,
                                          std::size_t i) const {
        std::size_t points = 0;
        if constexpr (has_surface_walls) {
            if (i >= particles.owned_count() || !particles.is_free(i))
                return 0.0;
            for_each_wall(walls_, [&](const auto& wall, std::size_t) {
                if constexpr (SurfaceWall<std::decay_t<decltype(wall)>>)
                    points += points_near(wall, particles, cutoff, static_cast<Index>(i), 0.0);
            });
        }
        return static_cast<double>(points);
    }

private:
    // The free particles near one BoundedApproachWall, ascending.
    struct Candidates {
        std::vector<Index> near;
        double wall_time = 0.0; // when the walls stood where the list was made [s]
        bool valid = false;
    };

    // Particle i against analytic wall k: forces into the store, everything shared into `part`.
    template <ForcePass P, class WallType, class Observer>
    void visit(const WallType& wall, std::int32_t k, Index i,
               typename WallContactHistory<state>::Reader& history, Part& part, const Inputs& in,
               Observer& observer) {
        ParticleStore& particles = in.particles;
        if (!particles.is_free(i))
            return;
        WallLoad& load = part.loads[static_cast<std::size_t>(k)];
        const std::uint32_t t_w = wall.type();
        const double r_i = particles.radius(i);
        const std::uint32_t t_i = particles.type(i);
        const Vec3& x_i = particles.position(i);
        const Vec3 centre = wall.torque_centre();
        wall.for_each_contact(x_i, r_i + in.cutoff.range(t_i, t_w), [&](const WallContactPoint& c) {
            const BodyState body{x_i, particles.velocity(i), particles.angular_velocity(i), r_i,
                                 particles.mass(i)};
            const ContactGeometry g =
                sphere_wall(body, c.point, c.velocity, c.angular_velocity, in.time_step);
            const result r = Model::evaluate(in.params_table(t_i, t_w), g, history.get(i, c.key));
            if (!r.active)
                return;
            if constexpr (P.commit)
                part.commits.push_back({static_cast<std::uint32_t>(k), c.key, i, r.state});
            particles.force(i) += r.force_i;
            particles.torque(i) += r.torque_i;
            load.force -= r.force_i;
            load.torque += (c.point - centre).cross(-r.force_i) + r.torque_j;
            part.energy.elastic += r.elastic_energy;
            part.energy.damping_power += r.damping_power;
            part.energy.friction_dissipated += r.friction_dissipated;
            const double ratio = g.overlap / r_i;
            if (ratio > part.worst.ratio)
                part.worst = {ratio, i, i, k};
            if constexpr (ContactObserver<Observer, result>)
                observer.on_contact(
                    ContactRecord<result>{particles.id(i), ParticleStore::invalid_id, k, g, r});
        });
    }

    // The arrays a wall contact reads that the pair loop does not (so cold at 275 400), for a
    // particle this many visits ahead.
    static constexpr std::ptrdiff_t prefetch_distance = 8;
    static void prefetch_particle(const ParticleStore& particles, std::size_t i) noexcept {
        if (i < particles.owned_count()) {
            __builtin_prefetch(particles.masses().data() + i);
            __builtin_prefetch(particles.motions().data() + i);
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
    void refresh_candidates(const ParticleStore& particles, double skin, const PairCutoff& cutoff) {
        if (!(skin > 0.0))
            return;
        for_each_wall(walls_, [&](const auto& wall, std::size_t k) {
            if constexpr (BoundedApproachWall<std::decay_t<decltype(wall)>>) {
                Candidates& c = candidates_[k];
                if (!c.valid || wall.approach_bound(std::abs(time_ - c.wall_time)) > 0.5 * skin)
                    find_candidates(wall, particles, cutoff, 1.5 * skin, c);
            }
        });
    }

    template <class WallType>
    void find_candidates(const WallType& wall, const ParticleStore& particles,
                         const PairCutoff& cutoff, double margin, Candidates& c) {
        c.near.clear();
        for (Index i = 0; i < particles.owned_count(); ++i)
            if (particles.is_free(i) && points_near(wall, particles, cutoff, i, margin) > 0)
                c.near.push_back(i);
        c.wall_time = time_;
        c.valid = true;
    }

    // The points of the wall within interaction range + margin [m] of particle i.
    template <class WallType>
    [[nodiscard]] static std::size_t points_near(const WallType& wall,
                                                 const ParticleStore& particles,
                                                 const PairCutoff& cutoff, Index i, double margin) {
        std::size_t points = 0;
        wall.for_each_contact(particles.position(i),
                              particles.radius(i) + cutoff.range(particles.type(i), wall.type()) +
                                  margin,
                              [&](const WallContactPoint&) { ++points; });
        return points;
    }

    std::tuple<Walls...> walls_;
    WallContactHistory<state> history_;
    std::vector<Part> parts_;
    std::array<Candidates, count> candidates_;
    double time_ = 0.0;             // time the walls were last moved to [s]
    std::vector<Index> prescribed_; // wall-group members, wrapped every step
    std::array<WallLoad, count> loads_{};
};

} // namespace asperity::dem::detail
