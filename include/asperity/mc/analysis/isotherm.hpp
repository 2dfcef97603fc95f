#pragma once
// The isotherm driver (chapter 6 §III and §IV.B, Figs 6.7-6.11): muVT runs over a list of
// reservoir pressures, each point starting from the previous point's final configuration.
//   adsorption  pressures increasing, from the initial (usually empty) system;
//   desorption  pressures decreasing from a filled state (Fig 6.10): by default the adsorption
//               branch's last state (the seed's protocol; the top pressure is not repeated), or
//               with DesorptionStart::fresh its own point at the top pressure equilibrated from
//               the initial system.
// Each point: `equilibrate_moves` with step tuning, then `production_moves` averaged, the
// molecule count sampled after every move; the loading's error from BlockAverage (statistical
// inefficiency estimated); the drift test of analysis/equilibration_test.hpp between the halves
// of the production window. A point that fails it is flagged (equilibrated = false) and kept:
// nothing is re-run. Each point has its own generator seed (point_seed), so a point's result
// depends only on its starting configuration and the plan.
// Branches that do not depend on each other (adsorption and a fresh desorption) run on separate
// threads (SweepOptions::threads); the results do not depend on the thread count. With a
// journal (analysis/isotherm_journal.hpp) every finished point is recorded at once, and a
// resumed sweep continues each branch from its last recorded state, bit-identically.
#include "asperity/core/checkpoint_identity.hpp"
#include "asperity/core/error.hpp"
#include "asperity/core/number_text.hpp"
#include "asperity/mc/analysis/equilibration_test.hpp"
#include "asperity/mc/analysis/isotherm_journal.hpp"
#include "asperity/mc/analysis/isotherm_point.hpp"
#include "asperity/mc/ensemble/grand_canonical.hpp"
#include "asperity/mc/io/checkpoint.hpp"
#include "asperity/mc/sampler.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace asperity::mc::analysis {

enum class Branches { adsorption, desorption, both };
enum class DesorptionStart { last_adsorption_state, fresh };

struct IsothermPlan {
    double temperature_K = 300.0;      ///< [K]
    std::vector<double> pressures_Pa;  ///< reservoir pressures [Pa], strictly increasing
    std::vector<double> fugacities_Pa; ///< the sampled fugacity [Pa] of each pressure
    Branches branches = Branches::adsorption;
    DesorptionStart desorption_start = DesorptionStart::last_adsorption_state;
    std::uint64_t equilibrate_moves = 0; ///< per point, with step tuning
    std::uint64_t production_moves = 2;  ///< per point, averaged (>= 2)
    std::uint64_t seed = 1;
    std::size_t unit_cells = 1;       ///< slit unit cells in the box (loadings per cell)
    double drift_z = default_drift_z; ///< z_max of the equilibration test

    /// Throws InvalidParameter naming the first bad entry.
    void validate() const {
        check::positive("temperature_K", temperature_K, "K");
        if (pressures_Pa.empty())
            throw InvalidParameter("number of pressures", 0.0, "[1, inf)");
        if (fugacities_Pa.size() != pressures_Pa.size())
            throw InvalidParameter("number of fugacities",
                                   static_cast<double>(fugacities_Pa.size()), "one per pressure");
        for (std::size_t i = 0; i < pressures_Pa.size(); ++i) {
            check::positive("pressure_Pa", pressures_Pa[i], "Pa");
            check::positive("fugacity_Pa", fugacities_Pa[i], "Pa");
            if (i > 0 && !(pressures_Pa[i] > pressures_Pa[i - 1]))
                throw InvalidParameter("pressure_Pa (must increase)", pressures_Pa[i],
                                       "above the previous pressure");
        }
        if (production_moves < 2)
            throw InvalidParameter("production_moves", static_cast<double>(production_moves),
                                   "[2, inf)");
        if (unit_cells == 0)
            throw InvalidParameter("unit_cells", 0.0, "[1, inf)");
        check::positive("drift_z", drift_z);
    }

    /// What a journal of this plan must repeat.
    void describe(CheckpointIdentity& id) const {
        id.add("isotherm.temperature_K", temperature_K);
        for (std::size_t i = 0; i < pressures_Pa.size(); ++i)
            id.add("isotherm.point." + std::to_string(i) + " (pressure_Pa fugacity_Pa)",
                   number_text(pressures_Pa[i]) + " " + number_text(fugacities_Pa[i]));
        id.add("isotherm.branches", branches == Branches::adsorption   ? "adsorption"
                                    : branches == Branches::desorption ? "desorption"
                                                                       : "both");
        id.add("isotherm.desorption_start",
               desorption_start == DesorptionStart::fresh ? "fresh" : "last adsorption state");
        id.add("isotherm.equilibrate_moves", equilibrate_moves);
        id.add("isotherm.production_moves", production_moves);
        id.add("isotherm.seed", seed);
        id.add("isotherm.unit_cells", unit_cells);
        id.add("isotherm.drift_z", drift_z);
    }
};

/// One point to compute: its branch and its index in the pressure list.
struct PointStep {
    Branch branch;
    std::size_t index;
};

/// The plan as chains of points; each chain continues one configuration, chains are independent.
[[nodiscard]] inline std::vector<std::vector<PointStep>> isotherm_chains(const IsothermPlan& plan) {
    const std::size_t n = plan.pressures_Pa.size();
    std::vector<PointStep> up, down;
    for (std::size_t i = 0; i < n; ++i)
        up.push_back({Branch::adsorption, i});
    const bool continued = plan.branches == Branches::both &&
                           plan.desorption_start == DesorptionStart::last_adsorption_state;
    for (std::size_t i = continued ? n - 1 : n; i-- > 0;)
        down.push_back({Branch::desorption, i});
    switch (plan.branches) {
    case Branches::adsorption:
        return {up};
    case Branches::desorption:
        return {down};
    case Branches::both:
        break;
    }
    if (!continued)
        return {up, down};
    up.insert(up.end(), down.begin(), down.end());
    return {up};
}

/// The generator seed of one point (splitmix64 of the sweep's seed, branch and index).
[[nodiscard]] constexpr std::uint64_t point_seed(std::uint64_t seed, PointStep step) noexcept {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL *
                                 (2 * step.index + 1 + (step.branch == Branch::desorption ? 1 : 0));
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

/// How a sweep runs: its journal (none: nullptr; opened with isotherm_identity() of the same
/// initial system and plan), the threads for independent chains, and at most how many points
/// to compute in this call (the rest is left for a resumed call, e.g. under a batch time limit).
struct SweepOptions {
    IsothermJournal* journal = nullptr;
    std::size_t threads = 1;
    std::size_t point_limit = std::numeric_limits<std::size_t>::max();
};

/// Points of `plan` not yet in `journal` (all of them without a journal).
[[nodiscard]] inline std::size_t pending_points(const IsothermPlan& plan,
                                                const IsothermJournal* journal) {
    std::size_t pending = 0;
    for (const auto& chain : isotherm_chains(plan))
        for (const PointStep& s : chain)
            pending += !(journal && journal->find(s.branch, s.index));
    return pending;
}

/// The default progress callback: ignores the moves done.
struct NoProgress {
    void operator()(std::uint64_t) const noexcept {}
};

/// The sweep's journal identity: the plan, the model (the system's checkpoint identity) and
/// the caller's entries.
template <io::CheckpointableSystem System>
[[nodiscard]] CheckpointIdentity isotherm_identity(const System& initial, const IsothermPlan& plan,
                                                   const CheckpointIdentity& extra) {
    CheckpointIdentity id;
    id.add("units", io::checkpoint_units);
    checkpoint_identity(initial, id);
    plan.describe(id);
    for (const auto& [key, value] : extra.entries())
        id.add("run." + key, value);
    return id;
}

namespace detail {

// The run identity of one point's state checkpoint.
inline CheckpointIdentity point_identity(const IsothermPlan& plan, PointStep step) {
    CheckpointIdentity id;
    id.add("branch", branch_name(step.branch));
    id.add("index", step.index);
    id.add("seed", plan.seed);
    id.add("equilibrate", plan.equilibrate_moves);
    id.add("production", plan.production_moves);
    return id;
}

template <class System, class MakeMoves>
auto point_sampler(const IsothermPlan& plan, PointStep step, const MakeMoves& make_moves,
                   System system) {
    auto moves = make_moves(std::as_const(system));
    return Sampler(GrandCanonical(plan.temperature_K, plan.fugacities_Pa[step.index]),
                   std::move(moves), std::move(system), point_seed(plan.seed, step));
}

// Runs one chain; returns its points (recorded ones from the journal, the rest computed).
template <class System, class MakeMoves, class Progress>
std::vector<IsothermPoint> run_chain(const System& initial, const MakeMoves& make_moves,
                                     const IsothermPlan& plan, const std::vector<PointStep>& chain,
                                     IsothermJournal* journal, std::atomic<std::size_t>& budget,
                                     Progress& progress) {
    std::vector<IsothermPoint> points;
    std::size_t k = 0;
    while (journal && k < chain.size()) {
        const auto recorded = journal->find(chain[k].branch, chain[k].index);
        if (!recorded)
            break;
        points.push_back(*recorded);
        ++k;
    }
    if (k == chain.size())
        return points;
    std::optional<System> state;
    if (k > 0) { // continue from the last recorded state (verified by load_checkpoint)
        auto sampler = point_sampler(plan, chain[k - 1], make_moves, System(initial));
        io::load_checkpoint(sampler, journal->state_file(chain[k - 1].branch, chain[k - 1].index),
                            point_identity(plan, chain[k - 1]));
        state.emplace(std::move(sampler.system()));
    } else {
        state.emplace(initial);
    }
    const double sites = static_cast<double>(initial.species().site_count());
    const double per_cell = 1.0 / static_cast<double>(plan.unit_cells);
    constexpr std::uint64_t report_every = 1000;
    for (; k < chain.size(); ++k) {
        std::size_t left = budget.load();
        do {
            if (left == 0) // the point limit is reached: leave the rest to a resumed call
                return points;
        } while (!budget.compare_exchange_weak(left, left - 1));
        const PointStep step = chain[k];
        auto sampler = point_sampler(plan, step, make_moves, std::move(*state));
        std::uint64_t unreported = 0;
        const auto count = [&](const auto&) {
            if (++unreported == report_every) {
                progress(unreported);
                unreported = 0;
            }
        };
        sampler.equilibrate(plan.equilibrate_moves, count);
        WindowAverage window(plan.production_moves);
        const auto start = std::chrono::steady_clock::now();
        sampler.run(plan.production_moves, [&](const auto& s) {
            window.add(static_cast<double>(s.system().molecule_count()) * per_cell);
            count(s);
        });
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress(unreported);

        IsothermPoint p;
        p.branch = step.branch;
        p.index = step.index;
        p.pressure_Pa = plan.pressures_Pa[step.index];
        p.fugacity_Pa = plan.fugacities_Pa[step.index];
        p.loading_per_unit_cell = window.whole().mean();
        p.loading_error = window.whole().error();
        p.carbon_per_unit_cell = sites * p.loading_per_unit_cell;
        const DriftTest drift = window.drift(plan.drift_z);
        p.drift_z = drift.z;
        p.equilibrated = drift.equilibrated;
        p.moves = plan.production_moves;
        p.moves_per_second =
            seconds > 0.0 ? static_cast<double>(plan.production_moves) / seconds : 0.0;
        if (journal)
            journal->record(p, sampler, point_identity(plan, step));
        points.push_back(p);
        state.emplace(std::move(sampler.system()));
    }
    return points;
}

} // namespace detail

/// Runs the isotherm `plan` from `initial` (the empty slit, say); `make_moves(system)` returns
/// the move set of a point (a fresh one per point, tuned in its equilibration); `progress(m)`
/// is called after every 1000 moves with the moves done since its last call, from the worker
/// threads (the caller synchronises). Returns the points in chain order: adsorption by
/// increasing pressure, then desorption by decreasing pressure (with a point limit, only the
/// points recorded or computed so far, each chain's a prefix). Throws InvalidParameter for a
/// bad plan and FileError for a recorded state that fails to verify.
template <io::CheckpointableSystem System, class MakeMoves, class Progress = NoProgress>
[[nodiscard]] std::vector<IsothermPoint>
run_isotherm(const System& initial, const MakeMoves& make_moves, const IsothermPlan& plan,
             const SweepOptions& options = {}, Progress progress = {}) {
    plan.validate();
    if (options.threads == 0)
        throw InvalidParameter("threads", 0.0, "[1, inf)");
    const auto chains = isotherm_chains(plan);
    std::vector<std::vector<IsothermPoint>> results(chains.size());
    std::vector<std::exception_ptr> errors(chains.size());
    std::atomic<std::size_t> next{0}, budget{options.point_limit};
    const auto worker = [&] {
        for (std::size_t c; (c = next++) < chains.size();) {
            try {
                results[c] = detail::run_chain(initial, make_moves, plan, chains[c],
                                               options.journal, budget, progress);
            } catch (...) {
                errors[c] = std::current_exception();
            }
        }
    };
    const std::size_t threads = std::min(options.threads, chains.size());
    {
        std::vector<std::jthread> pool;
        for (std::size_t t = 1; t < threads; ++t)
            pool.emplace_back(worker);
        worker();
    }
    for (const auto& e : errors)
        if (e)
            std::rethrow_exception(e);
    std::vector<IsothermPoint> points;
    for (const auto& r : results)
        points.insert(points.end(), r.begin(), r.end());
    return points;
}

} // namespace asperity::mc::analysis
