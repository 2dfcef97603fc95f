#pragma once
// The engine's pair kernel (Cabana's per-pair functor over a list traversal, HOOMD's
// evaluator): free templates over the contact model and the boundary, run by the Simulation on
// each force block's rows of the half list. sift_block walks them in chunks of listed pairs:
// pass 1 (sift) finds the pairs within range without a branch on the outcome, requesting the
// partners' data and history slots ahead; pass 2 evaluates them, one by one (pair) or, for a
// lane-parallel model, lanes::width at a time (lane_group), and adds forces, torques, energies
// and the worst overlap in list order (apply), so that both give the same sums bit for bit.
#include "asperity/core/inline.hpp"
#include "asperity/core/lanes.hpp"
#include "asperity/core/type_pair_table.hpp"
#include "asperity/dem/contact/geometry.hpp"
#include "asperity/dem/history/contact_history.hpp"
#include "asperity/dem/neighbour/half_pair_list.hpp"
#include "asperity/dem/neighbour/pair_cutoff.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/simulation/concepts.hpp"
#include "asperity/dem/simulation/detail/force_blocks.hpp"
#include "asperity/dem/simulation/detail/force_pass.hpp"
#include "asperity/dem/simulation/step_energy.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace asperity::dem::detail {

// Everything the pair kernel reads, gathered once per block as raw pointers and local
// copies (the force stores cannot alias them, so they stay in registers).
template <class Model, class Boundary>
struct PairKernel {
    using state = typename Model::state;
    using params = typename Model::params;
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
    Boundary boundary;
    const ParticleStore::Id* ids; // for an observer's records only
};

// The kernel of force block `block` (single: the only one) over the half list `list`.
template <class Model, class Boundary>
[[nodiscard]] PairKernel<Model, Boundary>
pair_kernel(const HalfPairList& list, ContactHistory<typename Model::state>& history,
            ParticleStore& particles, Block& block, bool single,
            const TypePairTable<typename Model::params>& params, const PairCutoff& cutoff,
            double dt, const Boundary& boundary) {
    return {list.offsets.data(),
            list.partners.data(),
            static_cast<std::uint32_t>(std::max<std::size_t>(list.size(), 1) - 1),
            history.states().data(),
            history.active().data(),
            particles.positions().data(),
            particles.velocities().data(),
            particles.angular_velocities().data(),
            particles.radii().data(),
            particles.masses().data(),
            particles.inverse_masses().data(),
            particles.types().data(),
            particles.forces().data(),
            particles.torques().data(),
            block.force.data(),
            block.torque.data(),
            block.spill_lo,
            single ? 0 : block.row_begin,
            single ? particles.total_count() : block.row_end - block.row_begin,
            &params(0, 0),
            cutoff.range_row(0),
            params.type_count(),
            dt,
            boundary,
            particles.ids().data()};
}

// A partner's data is wherever the spatial order put it, and beyond a few thousand
// particles mostly not in L1/L2, where no hardware prefetcher can guess it: requested this
// many pairs ahead (across row ends), its lines arrive while the pairs before it are
// computed. 8 beat 4 and 16; the 8-byte arrays (radius, 1/m) hold 8 particles per line and
// gain nothing (docs/engine-core.md, Performance).
inline constexpr std::uint32_t prefetch_distance = 8;
// History slots are requested this many listed pairs ahead (~1.5 kB): far enough for large
// beds, whose slots miss the caches (benchmarks/RESULTS.md).
inline constexpr std::uint32_t state_prefetch_distance = 64;
// Listed pairs sifted at a time by sift_block: ~60 in range, i.e. ~8 lane groups per chunk
// with one short group (128 beat 64 with lanes: benchmarks/RESULTS.md).
inline constexpr std::uint32_t sift_chunk = 128;
template <class Kernel>
[[gnu::always_inline]] inline void prefetch_partner(const Kernel& c, std::uint32_t j) noexcept {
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
template <ForcePass P, class Model, class Boundary>
[[gnu::noinline]] std::uint32_t sift(const PairKernel<Model, Boundary>& c, std::uint32_t first,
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
        // across rows they cost registers and ran slower.
        const double cut =
            c.radius[i] + c.radius[j] + c.range_table[c.type[i] * c.types + c.type[j]];
        const bool inside = branch.squaredNorm() < cut * cut;
        near[n] = {k, i, branch};
        n += inside;
        if constexpr (P.commit) {
            if (c.active[k] & !inside) { // left interaction range: drop the history
                c.active[k] = 0;
                c.states[k] = typename Model::state{};
            }
        }
    }
    row = {i, row_end_k, minimum_image};
    return n;
}

// What one active pair adds to its particles and the step's sums.
struct PairEffect {
    Vec3 force_i, torque_i, torque_j;
    double overlap, elastic_energy, damping_power, friction_dissipated;
};
// Adds it: forces and torques (j's to the store or the spill), energies, worst overlap.
template <ForcePass P, class Kernel>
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
        worst = {e.overlap / r_min, static_cast<ParticleStore::Index>(i), j, -1};
}

// One pair within range: evaluate, commit the history, add the forces.
template <ForcePass P, class Model, class Boundary, class Observer>
ASPERITY_HOT_INLINE void pair(const PairKernel<Model, Boundary>& c, const Near& near,
                              StepEnergy& energy, Worst& worst, Observer& observer) {
    using result = typename Model::result;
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
    if constexpr (ContactObserver<Observer, result>)
        observer.on_contact(ContactRecord<result>{c.ids[i], c.ids[j], -1, g, r});
}

// Up to lanes::width pairs found by sift_block, evaluated side by side (core/lanes.hpp)
// when they share a type pair, else one by one; the results are applied in list order, so
// they are those of pair() bit for bit. A short group repeats its last pair in the spare
// lanes and ignores them.
template <ForcePass P, class Model, class Boundary, class Observer>
ASPERITY_HOT_INLINE void lane_group(const PairKernel<Model, Boundary>& c, const Near* near,
                                    std::uint32_t count, StepEnergy& energy, Worst& worst,
                                    Observer& observer) {
    using state = typename Model::state;
    using result = typename Model::result;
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
                                lane([&](std::size_t l) { return c.radius[index[l]]; }), Real(0.0)};
    };
    const lanes::Vec branch{
        lane([&](std::size_t l) { return near[std::min<std::size_t>(l, count - 1)].branch.x(); }),
        lane([&](std::size_t l) { return near[std::min<std::size_t>(l, count - 1)].branch.y(); }),
        lane([&](std::size_t l) { return near[std::min<std::size_t>(l, count - 1)].branch.z(); })};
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
                  g.overlap[l], r.elastic_energy[l], r.damping_power[l], r.friction_dissipated[l]},
                 energy, worst);
        if constexpr (ContactObserver<Observer, result>)
            observer.on_contact(
                ContactRecord<result>{c.ids[i[l]], c.ids[j[l]], -1, at(g, l), at(r, l, *refs[l])});
    }
}

// The rows [row_begin, row_end), in chunks of sift_chunk listed pairs, each in two passes.
// Pass 1 finds the pairs within range without a branch on the outcome: whether a listed
// partner touches is a coin toss the predictor loses, and a mispredicted branch there would
// discard the overlapping work of the contacts after it. Pass 2 evaluates the pairs found,
// across row ends, with no unpredictable branch between one contact and the next.
// meet_walls(upto) advances `sweep` (the block's WallPass sweep) to the rows below upto.
template <ForcePass P, class Model, class Boundary, class Sweep, class MeetWalls, class Observer>
ASPERITY_HOT_INLINE void sift_block(const PairKernel<Model, Boundary>& c, std::size_t row_begin,
                                    std::size_t row_end, double margin, StepEnergy& energy,
                                    Worst& worst, const Sweep& sweep, const MeetWalls& meet_walls,
                                    Observer& observer) {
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
            meet_walls(row.i);
    }
    meet_walls(sweep.end);
}

} // namespace asperity::dem::detail
