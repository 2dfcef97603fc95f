#pragma once
// Checkpoint and restart of a Simulation (container format: checkpoint_file.hpp).
//
//   io::save_checkpoint("run.ckpt", sim, &rng);                    // any time between steps
//   ...                                                            // later, in a new process:
//   Sim sim(io::load_checkpoint_particles("run.ckpt"), params, config, boundary, ...walls);
//   io::restore_checkpoint("run.ckpt", sim, &rng);
//
// Saved: every particle field (radius, mass, inertia, type, id, motion, group, position,
// velocity, angular velocity, orientation, force, torque) in the current index order, the time
// and step count, the neighbour-rebuild counter and (Verlet list) the positions at the last
// build, the wall loads of the last force evaluation, each wall group's state (member ids in
// member order, pivot, mass, reference offsets, the motion's time / position / speed), the pair
// and analytic-wall contact histories (the model's state bytes), the contact model's name
// (its laws' names, law_name.hpp) and state size, and optionally the state of a
// std::mt19937_64 (a pour's generator). The file is verified in full before anything is
// restored; a truncated, corrupted or mismatched file (another contact model, another particle
// count or wall pack), a section whose length is not its count of values, a non-finite
// vector, a particle id saved twice or an unknown motion is refused with FileError (a bad
// particle field that ParticleStore::add refuses, with InvalidParameter).
//
// Bit-for-bit continuation. The restart installs the saved forces, torques and histories
// without re-evaluating the contacts (a re-evaluation would advance history springs a second
// time), puts the particles back into the saved index order, rebuilds the neighbour list from
// the positions of the saved run's last build and restores the rebuild counter, so the list,
// its partition into force-loop blocks, the steps at which the list is rebuilt and the particles
// are re-sorted (sort_interval > 0), and so every summation order are the saved run's. The rule:
// a restart continues bit-for-bit when it uses the same SimulationConfig (in particular the
// same `threads`; with or without OpenMP) and the same policies and walls. With another
// `threads` it continues the same state correctly, but the force on a particle is summed in
// another order, so trajectories differ from the uninterrupted run in the last bits and then
// diverge as any chaotic many-body run does (a documented, accepted difference, not refused).
// Ids: particles are re-added in ascending id order, so ids are kept when they were 0..N-1 (no
// particle ever removed) and otherwise renumbered by rank, which keeps every pair's (i, j)
// orientation and thus the meaning of its history.
// Wall groups of particles (ParticleWall) are saved through checkpoint_state(); a wall group
// whose motion has none does not compile here.
#include "asperity/core/error.hpp"
#include "asperity/dem/contact/composition_registry.hpp"
#include "asperity/dem/history/contact_history.hpp"
#include "asperity/dem/history/wall_contact_history.hpp"
#include "asperity/dem/io/checkpoint_file.hpp"
#include "asperity/dem/neighbour/concepts.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/wall/concepts.hpp"
#include "asperity/dem/wall/for_each_wall.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace asperity::dem::io {

namespace detail {

constexpr std::uint32_t tag(const char* four) {
    return section_tag(four);
}

// Calls f(wall, k) for every wall group of particles (ParticleWall) of the pack.
template <class Sim, class Function>
void for_each_particle_wall(Sim& sim, Function&& f) {
    for_each_wall(sim.walls(), [&](auto& wall, std::size_t k) {
        if constexpr (ParticleWall<std::decay_t<decltype(wall)>>) {
            static_assert(
                requires { wall.checkpoint_state(); },
                "asperity: this wall group's motion has no checkpoint_state() "
                "(see WallGroupMotion)");
            f(wall, k);
        }
    });
}
inline std::uint32_t wall_group_tag(char kind, std::size_t k) {
    const char four[4] = {'W', 'G', kind, static_cast<char>(k)};
    return section_tag(std::string_view(four, 4));
}

// Eigen vectors are not trivially copyable: stored as their coefficients.
template <class V>
std::vector<double> flat(std::span<const V> values) {
    std::vector<double> out;
    out.reserve(values.size() * V::Coefficients::SizeAtCompileTime);
    for (const V& v : values)
        for (int k = 0; k < V::Coefficients::SizeAtCompileTime; ++k)
            out.push_back(v.coeffs()[k]);
    return out;
}
inline std::vector<double> flat(std::span<const Vec3> values) {
    std::vector<double> out;
    out.reserve(3 * values.size());
    for (const Vec3& v : values)
        out.insert(out.end(), {v.x(), v.y(), v.z()});
    return out;
}
inline void require_finite(const CheckpointReader& r, std::uint32_t tag,
                           const std::vector<double>& values) {
    for (std::size_t k = 0; k < values.size(); ++k)
        if (!std::isfinite(values[k]))
            r.fail("non-finite number " + std::to_string(values[k]) + " in section '" +
                   std::string(reinterpret_cast<const char*>(&tag), 4) + "' (entry " +
                   std::to_string(k) + ")");
}
inline void put_vectors(CheckpointWriter& w, std::uint32_t tag, std::vector<double> values) {
    w.put(tag, std::span<const double>(values));
}
// n vectors of finite numbers (a non-finite one is refused, naming the section).
inline std::vector<Vec3> get_vec3(const CheckpointReader& r, std::uint32_t tag, std::size_t n) {
    const auto c = r.get<double>(tag, 3 * n);
    require_finite(r, tag, c);
    std::vector<Vec3> out(n);
    for (std::size_t i = 0; i < n; ++i)
        out[i] = Vec3(c[3 * i], c[3 * i + 1], c[3 * i + 2]);
    return out;
}
inline std::vector<Quat> get_quat(const CheckpointReader& r, std::uint32_t tag, std::size_t n) {
    const auto c = r.get<double>(tag, 4 * n);
    require_finite(r, tag, c);
    std::vector<Quat> out(n);
    for (std::size_t i = 0; i < n; ++i) // coeffs() order: x, y, z, w
        out[i] = Quat(c[4 * i + 3], c[4 * i], c[4 * i + 1], c[4 * i + 2]);
    return out;
}

struct PairKey {
    std::uint64_t id_i, id_j;
};
struct WallKey {
    std::uint64_t particle;
    std::uint32_t wall, key;
};

/// The contact model as its laws' names spell it (law_name.hpp), e.g.
/// "Contact<hertz, viscoelastic, history, none, none>": a checkpoint restores only into the
/// same composition (two laws' states can have the same size and mean different things).
template <class Model>
[[nodiscard]] std::string model_name() {
    return describe(composition_names_v<Model>);
}

} // namespace detail

template <class Sim>
void save_checkpoint(const std::filesystem::path& path, const Sim& sim,
                     const std::mt19937_64* rng = nullptr) {
    using State = typename Sim::state;
    const ParticleStore& p = sim.particles();
    using detail::tag;
    CheckpointWriter w;
    w.put_value(tag("NPRT"), static_cast<std::uint64_t>(p.owned_count()));
    w.put_value(tag("SSIZ"), static_cast<std::uint64_t>(sizeof(State)));
    const std::string model = detail::model_name<typename Sim::model>();
    w.put(tag("MODL"), std::span<const char>(model.data(), model.size()));
    w.put_value(tag("TIME"), sim.time());
    w.put_value(tag("STEP"), sim.step_count());
    const auto n = p.owned_count();
    w.put(tag("RADI"), p.radii().first(n));
    w.put(tag("MASS"), p.masses().first(n));
    w.put(tag("INER"), p.inertias().first(n));
    w.put(tag("TYPE"), p.types().first(n));
    w.put(tag("IDEN"), p.ids().first(n));
    w.put(tag("MOTN"), p.motions().first(n));
    w.put(tag("GRUP"), p.groups().first(n));
    detail::put_vectors(w, tag("POSN"), detail::flat(p.positions().first(n)));
    detail::put_vectors(w, tag("VELO"), detail::flat(p.velocities().first(n)));
    detail::put_vectors(w, tag("OMEG"), detail::flat(p.angular_velocities().first(n)));
    detail::put_vectors(w, tag("ORNT"), detail::flat(p.orientations().first(n)));
    detail::put_vectors(w, tag("FORC"), detail::flat(p.forces().first(n)));
    detail::put_vectors(w, tag("TORQ"), detail::flat(p.torques().first(n)));
    w.put_value(tag("NBLD"), sim.rebuild_count());
    if constexpr (BuildPositionsStructure<std::decay_t<decltype(sim.neighbours())>>)
        detail::put_vectors(
            w, tag("NREF"),
            detail::flat(std::span<const Vec3>(sim.neighbours().reference_positions())));
    std::vector<double> loads;
    for (std::size_t k = 0; k < Sim::wall_count; ++k) {
        const WallLoad& l = sim.wall_load(k);
        loads.insert(loads.end(), {l.force.x(), l.force.y(), l.force.z(), l.torque.x(),
                                   l.torque.y(), l.torque.z()});
    }
    detail::put_vectors(w, tag("WLOD"), std::move(loads));
    detail::for_each_particle_wall(sim, [&](const auto& wall, std::size_t k) {
        w.put(detail::wall_group_tag('I', k),
              std::span<const ParticleStore::Id>(wall.member_ids()));
        const std::vector<double> state = wall.checkpoint_state();
        w.put(detail::wall_group_tag('S', k), std::span<const double>(state));
    });

    std::vector<detail::PairKey> pair_keys;
    std::vector<State> pair_states;
    sim.pair_history().for_each_active(sim.neighbours().pairs(), p,
                                       [&](std::uint64_t i, std::uint64_t j, const State& s) {
                                           pair_keys.push_back({i, j});
                                           pair_states.push_back(s);
                                       });
    w.put(tag("PKEY"), std::span<const detail::PairKey>(pair_keys));
    w.put(tag("PSTA"), std::span<const State>(pair_states));
    std::vector<detail::WallKey> wall_keys;
    std::vector<State> wall_states;
    sim.wall_history().for_each([&](const WallContactKey& k, const State& s) {
        wall_keys.push_back({k.particle, k.wall, k.key});
        wall_states.push_back(s);
    });
    // Sorted, so the file does not depend on the hash map's iteration order.
    std::vector<std::size_t> order(wall_keys.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const auto &x = wall_keys[a], &y = wall_keys[b];
        return std::tie(x.particle, x.wall, x.key) < std::tie(y.particle, y.wall, y.key);
    });
    std::vector<detail::WallKey> sorted_keys;
    std::vector<State> sorted_states;
    for (const std::size_t k : order) {
        sorted_keys.push_back(wall_keys[k]);
        sorted_states.push_back(wall_states[k]);
    }
    w.put(tag("WKEY"), std::span<const detail::WallKey>(sorted_keys));
    w.put(tag("WSTA"), std::span<const State>(sorted_states));
    if (rng != nullptr) {
        std::ostringstream text;
        text << *rng;
        const std::string s = text.str();
        w.put(tag("RNG1"), std::span<const char>(s.data(), s.size()));
    }
    w.write(path);
}

/// The particles of a checkpoint, to construct the restarted Simulation with (in the saved
/// index order; ids as described above).
[[nodiscard]] inline ParticleStore load_checkpoint_particles(const std::filesystem::path& path) {
    using detail::tag;
    const CheckpointReader r(path);
    const auto n = static_cast<std::size_t>(r.get_value<std::uint64_t>(tag("NPRT")));
    const auto radius = r.get<double>(tag("RADI"), n);
    const auto mass = r.get<double>(tag("MASS"), n);
    const auto inertia = r.get<double>(tag("INER"), n);
    const auto type = r.get<std::uint32_t>(tag("TYPE"), n);
    const auto id = r.get<ParticleStore::Id>(tag("IDEN"), n);
    const auto motion = r.get<Motion>(tag("MOTN"), n);
    const auto group = r.get<std::int32_t>(tag("GRUP"), n);
    const auto x = detail::get_vec3(r, tag("POSN"), n);
    const auto v = detail::get_vec3(r, tag("VELO"), n);
    const auto w = detail::get_vec3(r, tag("OMEG"), n);
    const auto q = detail::get_quat(r, tag("ORNT"), n);
    const auto f = detail::get_vec3(r, tag("FORC"), n);
    const auto t = detail::get_vec3(r, tag("TORQ"), n);
    // Add in ascending id order (ids become ranks), then restore the saved index order.
    std::vector<ParticleStore::Index> by_id(n);
    std::iota(by_id.begin(), by_id.end(), 0);
    std::sort(by_id.begin(), by_id.end(), [&](auto a, auto b) { return id[a] < id[b]; });
    for (std::size_t k = 0; k < n; ++k) {
        if (k > 0 && id[by_id[k]] == id[by_id[k - 1]])
            r.fail("particle id " + std::to_string(id[by_id[k]]) + " is saved twice");
        if (motion[k] > Motion::prescribed)
            r.fail("unknown motion " + std::to_string(static_cast<int>(motion[k])) +
                   " of the particle saved at index " + std::to_string(k));
    }
    ParticleStore store;
    store.reserve(n);
    std::vector<ParticleStore::Index> added_at(n);
    for (std::size_t k = 0; k < n; ++k) {
        const auto s = by_id[k];
        ParticleSpec spec;
        spec.radius = radius[s];
        spec.mass = mass[s];
        spec.inertia = inertia[s];
        spec.type = type[s];
        spec.position = x[s];
        spec.velocity = v[s];
        spec.angular_velocity = w[s];
        spec.motion = motion[s];
        spec.group = group[s];
        added_at[s] = store.add(spec);
    }
    store.reorder(added_at); // new index s holds the particle saved at index s
    for (ParticleStore::Index i = 0; i < n; ++i) {
        store.orientation(i) = q[i]; // exactly (add() normalises)
        store.force(i) = f[i];
        store.torque(i) = t[i];
    }
    return store;
}

/// Restores clock, forces, torques and histories into `sim`, which was constructed from
/// load_checkpoint_particles(path) and the run's parameters; `rng` receives the saved
/// generator state (FileError if the file has none).
template <class Sim>
void restore_checkpoint(const std::filesystem::path& path, Sim& sim,
                        std::mt19937_64* rng = nullptr) {
    using State = typename Sim::state;
    using detail::tag;
    const CheckpointReader r(path);
    const auto n = static_cast<std::size_t>(r.get_value<std::uint64_t>(tag("NPRT")));
    ParticleStore& p = sim.particles();
    if (n != p.owned_count())
        r.fail("holds " + std::to_string(n) + " particles, the Simulation has " +
               std::to_string(p.owned_count()) + " (construct it from load_checkpoint_particles)");
    const auto saved_model = r.get<char>(tag("MODL"));
    const std::string model = detail::model_name<typename Sim::model>();
    if (std::string(saved_model.begin(), saved_model.end()) != model)
        r.fail("written by the contact model " +
               std::string(saved_model.begin(), saved_model.end()) + ", this Simulation's is " +
               model);
    if (r.get_value<std::uint64_t>(tag("SSIZ")) != sizeof(State))
        r.fail("contact state of " + std::to_string(r.get_value<std::uint64_t>(tag("SSIZ"))) +
               " bytes, this model's has " + std::to_string(sizeof(State)) +
               " (another contact model)");
    const auto saved_id = r.get<ParticleStore::Id>(tag("IDEN"), n);
    std::vector<ParticleStore::Id> sorted = saved_id;
    std::sort(sorted.begin(), sorted.end());
    const auto new_id = [&](ParticleStore::Id old) -> ParticleStore::Id {
        const auto at = std::lower_bound(sorted.begin(), sorted.end(), old);
        if (at == sorted.end() || *at != old)
            r.fail("history refers to unknown particle id " + std::to_string(old));
        return static_cast<ParticleStore::Id>(at - sorted.begin());
    };
    const auto pair_keys = r.get<detail::PairKey>(tag("PKEY"));
    const auto pair_states = r.get<State>(tag("PSTA"), pair_keys.size());
    const auto wall_keys = r.get<detail::WallKey>(tag("WKEY"));
    const auto wall_states = r.get<State>(tag("WSTA"), wall_keys.size());
    const auto position = detail::get_vec3(r, tag("POSN"), n);
    const auto velocity = detail::get_vec3(r, tag("VELO"), n);
    const auto spin = detail::get_vec3(r, tag("OMEG"), n);
    const auto orientation = detail::get_quat(r, tag("ORNT"), n);
    const auto force = detail::get_vec3(r, tag("FORC"), n);
    const auto torque = detail::get_vec3(r, tag("TORQ"), n);
    const auto rebuilds = r.get_value<std::uint64_t>(tag("NBLD"));
    std::vector<Vec3> build_positions;
    if constexpr (BuildPositionsStructure<std::decay_t<decltype(sim.neighbours())>>)
        build_positions = detail::get_vec3(r, tag("NREF"), n);
    const auto load_values = r.get<double>(tag("WLOD"), 6 * Sim::wall_count);
    std::array<WallLoad, Sim::wall_count> loads;
    for (std::size_t k = 0; k < Sim::wall_count; ++k) {
        const double* l = load_values.data() + 6 * k;
        loads[k] = {Vec3(l[0], l[1], l[2]), Vec3(l[3], l[4], l[5])};
    }
    std::vector<ParticleStore::Id> ids(n);
    for (std::size_t s = 0; s < n; ++s)
        ids[s] = new_id(saved_id[s]);
    // Wall groups: tried on a copy first, so a mismatch is refused before anything changes.
    const auto restore_walls = [&](bool for_real) {
        detail::for_each_particle_wall(sim, [&](auto& wall, std::size_t k) {
            std::vector<ParticleStore::Id> members;
            for (const auto id : r.get<ParticleStore::Id>(detail::wall_group_tag('I', k)))
                members.push_back(new_id(id));
            const auto state = r.get<double>(detail::wall_group_tag('S', k));
            auto copy = wall;
            try {
                copy.restore_checkpoint_state(members, state);
            } catch (const InvalidParameter& e) {
                r.fail(std::string("wall ") + std::to_string(k) + ": " + e.what());
            }
            if (for_real)
                wall = std::move(copy);
        });
    };
    restore_walls(false);
    std::string rng_state;
    if (rng != nullptr) {
        const auto chars = r.get<char>(tag("RNG1"));
        rng_state.assign(chars.begin(), chars.end());
    }
    // Everything is read and checked: now install. The constructor may have re-sorted the
    // particles and moved the wall groups: put back the saved order, then every dynamic field.
    restore_walls(true);
    sim.restore_layout(ids, build_positions, rebuilds, loads);
    for (ParticleStore::Index i = 0; i < n; ++i) {
        p.position(i) = position[i];
        p.velocity(i) = velocity[i];
        p.angular_velocity(i) = spin[i];
        p.orientation(i) = orientation[i];
        p.force(i) = force[i];
        p.torque(i) = torque[i];
    }
    std::vector<typename std::decay_t<decltype(sim.pair_history())>::KeyedEntry> entries;
    entries.reserve(pair_keys.size());
    for (std::size_t k = 0; k < pair_keys.size(); ++k)
        entries.push_back({new_id(pair_keys[k].id_i), new_id(pair_keys[k].id_j), pair_states[k]});
    std::vector<std::pair<WallContactKey, State>> walls;
    walls.reserve(wall_keys.size());
    for (std::size_t k = 0; k < wall_keys.size(); ++k)
        walls.push_back(
            {{new_id(wall_keys[k].particle), wall_keys[k].wall, wall_keys[k].key}, wall_states[k]});
    // Installed into the current neighbour list; the forces set above are kept.
    if (sim.restore_history(entries, walls) != entries.size())
        r.fail("a saved contact pair is not in the neighbour list of the restored particles");
    sim.set_clock(r.get_value<double>(tag("TIME")), r.get_value<std::uint64_t>(tag("STEP")));
    if (rng != nullptr) {
        std::istringstream text(rng_state);
        text >> *rng;
        if (!text)
            r.fail("unreadable generator state");
    }
}

} // namespace asperity::dem::io
