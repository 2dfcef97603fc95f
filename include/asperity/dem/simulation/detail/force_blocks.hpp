#pragma once
// The force blocks of a Simulation: the half list's rows cut into one block per thread, of
// about equal cost, and the per-particle passes' parts that follow them. A block adds the
// forces on its own rows' particles straight into the store and those on other particles
// (partners across a block boundary) into its spill buffers, reduced in block order, so the
// result depends on the partition only, never on the schedule.
#include "asperity/core/parallel.hpp"
#include "asperity/dem/neighbour/half_pair_list.hpp"
#include "asperity/dem/neighbour/pair_cutoff.hpp"
#include "asperity/dem/particles/particle_store.hpp"
#include "asperity/dem/simulation/detail/force_pass.hpp"
#include "asperity/dem/simulation/step_energy.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace asperity::dem::detail {

// A listed pair is closer than its cut-off + skin at the build and each particle moved less
// than skin / 2 since (and is at most skin / 2 outside the box, which is wrapped at every
// rebuild): no partner is farther than this, and a row farther than this from every periodic
// face sees all its partners directly, without the minimum image.
[[nodiscard]] inline double image_margin(const PairCutoff& cutoff, double skin) noexcept {
    return 2.0 * cutoff.max_radius() + cutoff.max_range() + 2.0 * skin;
}

// Rows [row_begin, row_end) of the half list. Only the entries of `foreign` (found when the
// list is built) are zeroed, written and reduced: with periodic seams the span is most of the
// store, the foreign particles a few per cent of it.
struct Block {
    std::size_t row_begin = 0, row_end = 0;
    std::vector<std::uint32_t> foreign; // partners outside the own rows, ascending
    std::size_t spill_lo = 0;           // foreign.front(): where the spill buffers start
    std::vector<Vec3> force, torque;    // spill buffers (threads > 1), reduced in block order
    StepEnergy energy;
    Worst worst;

    void clear_spill() noexcept {
        for (const std::uint32_t j : foreign) {
            force[j - spill_lo] = Vec3::Zero();
            torque[j - spill_lo] = Vec3::Zero();
        }
    }
};

// Gravity on free particles, zero torque, for particles [begin, end).
inline void reset_forces(ParticleStore& particles, const Vec3& gravity, std::size_t begin,
                         std::size_t end) noexcept {
    auto f = particles.forces();
    auto tq = particles.torques();
    const auto m = particles.masses();
    const auto motion = particles.motions();
    const Vec3 g = gravity;
    for (std::size_t i = begin; i < end; ++i) {
        f[i] = motion[i] == Motion::free ? Vec3(m[i] * g) : Vec3::Zero();
        tq[i] = Vec3::Zero();
    }
}

class ForceBlocks {
public:
    [[nodiscard]] std::size_t size() const noexcept { return blocks_.size(); }
    [[nodiscard]] Block& operator[](std::size_t b) noexcept { return blocks_[b]; }
    [[nodiscard]] const std::vector<Block>& blocks() const noexcept { return blocks_; }
    // Thread t's particles are [parts()[t], parts()[t + 1]): the rows of block t.
    [[nodiscard]] parallel::Parts parts() const noexcept { return parts_; }

    // Blocks of consecutive rows of about equal cost. A pair within interaction range costs
    // about twenty times a listed pair out of it (callgrind: ~300 against ~15 instructions),
    // and a pair seen through a periodic face about as much again (its partner sits far away
    // in the spatial order: a cache miss). Every row also costs 5 for its particle's share of
    // the per-particle passes, which run on the same parts (kick, drift, reset, guard: ~25
    // cycles, against ~100-150 for a contact): in a gas, with few contacts, those passes
    // dominate and would otherwise be split unevenly. A particle's contact with a surface wall
    // costs 45 (wall_contacts(i): the contact points of row i): the wall pass of the block that
    // owns the row visits it, scalar, with its history lookup and commit. Judged at the
    // positions of the build (Simulation::restore_layout calls this before it puts the current
    // positions back), so a restart gets the saved run's partition.
    template <class Boundary, class WallContacts>
    void partition(const HalfPairList& list, const ParticleStore& particles,
                   const Boundary& boundary, const PairCutoff& cutoff, double skin,
                   std::size_t threads, const WallContacts& wall_contacts) {
        const std::size_t nb = threads;
        blocks_.resize(nb);
        const std::size_t rows = list.rows();
        if (nb > 1)
            measure_row_costs(list, particles, boundary, cutoff, skin, wall_contacts);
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
        if (nb > 1) // each block on the thread that will run it
            parallel::for_each_part(parts_, rows, [&](std::size_t b, std::size_t, std::size_t) {
                find_foreign(list, blocks_[b]);
            });
    }

    // Adds the blocks' spill buffers to the store, in block order, for particles [begin, end).
    void reduce(ParticleStore& particles, std::size_t begin, std::size_t end) const noexcept {
        auto f = particles.forces();
        auto tq = particles.torques();
        for (const Block& block : blocks_) {
            const auto from = std::lower_bound(block.foreign.begin(), block.foreign.end(), begin);
            for (auto j = from; j != block.foreign.end() && *j < end; ++j) {
                f[*j] += block.force[*j - block.spill_lo];
                tq[*j] += block.torque[*j - block.spill_lo];
            }
        }
    }

    // The energies and the worst overlap of the blocks, in block order.
    void sum(StepEnergy& energy, Worst& worst) const noexcept {
        for (const Block& block : blocks_) {
            energy += block.energy;
            if (block.worst.ratio > worst.ratio)
                worst = block.worst;
        }
    }

    [[nodiscard]] std::size_t bytes() const noexcept {
        std::size_t b = 0;
        for (const Block& block : blocks_)
            b += (block.force.capacity() + block.torque.capacity()) * sizeof(Vec3) +
                 block.foreign.capacity() * sizeof(std::uint32_t);
        return b;
    }

private:
    // row_cost_[i] for every row, split over the current parts (a flowing system rebuilds
    // every few hundred steps; each row's cost is independent of the split).
    template <class Boundary, class WallContacts>
    void measure_row_costs(const HalfPairList& list, const ParticleStore& particles,
                           const Boundary& boundary, const PairCutoff& cutoff, double skin,
                           const WallContacts& wall_contacts) {
        constexpr double in_range_weight = 20.0, through_face_weight = 20.0, row_weight = 5.0,
                         wall_contact_weight = 45.0;
        row_cost_.resize(list.rows());
        const auto x = particles.positions();
        const auto radius = particles.radii();
        const auto type = particles.types();
        const double margin = image_margin(cutoff, skin);
        parallel::for_each_part(
            parts_, list.rows(), [&](std::size_t, std::size_t begin, std::size_t end) {
                for (std::size_t i = begin; i < end; ++i) {
                    double cost = row_weight + wall_contact_weight * wall_contacts(i);
                    const bool near_face = boundary.near_face(x[i], margin);
                    for (const std::uint32_t j : list.row(i)) {
                        const double cut = radius[i] + radius[j] + cutoff.range(type[i], type[j]);
                        const Vec3 direct = x[i] - x[j];
                        const Vec3 branch = near_face ? boundary.minimum_image(direct) : direct;
                        cost += branch.squaredNorm() < cut * cut ? in_range_weight : 1.0;
                        if (branch != direct)
                            cost += through_face_weight;
                    }
                    row_cost_[i] = cost;
                }
            });
    }

    // The partners of the block's rows outside them, ascending, and its spill buffers.
    static void find_foreign(const HalfPairList& list, Block& block) {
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

    std::vector<Block> blocks_;
    std::vector<std::size_t> parts_{0, 0}; // block boundaries (parts())
    std::vector<double> row_cost_;         // partition's estimate per row
};

} // namespace asperity::dem::detail
