// examples/piston: the piston damper with an adhesive micro-powder (ch. 4 §IV.C, Figs 4.7-4.10).
// One periodic unit: end walls at z = 0 and H, a disc of wall particles with a hole half way up
// oscillating at x = A sin(2 pi f t) (700 Hz), free particles of Table 4.1's material (JKR with
// Gamma_a / Gamma_r hysteresis, Thornton-Yin friction, mu 0.3) forced through the hole.
// Reported over the kept cycles (after --discard): the energy dissipated per cycle, the area
// of the loop of the drive force against the disc position (trapezoid over every step's (x, F),
// observe/cycle_work.hpp) with its cycle-to-cycle spread, and the energy budget over the same
// cycles: the disc's work must equal the budget's dissipation plus the change of the stored
// energy (kinetic, elastic, adhesive); `agreement` is their relative difference.
//   piston --preset demo --json --png loop.png
//   piston --preset seed --solid-fraction 0.5 --csv phi05.csv --checkpoint phi05.ckpt
//   sweep --program build/examples/piston --points fractions.csv ...   (Fig 4.10)
#include "example_support.hpp"

#include <asperity/dem/io/checkpoint.hpp>
#include <asperity/dem/io/vtk_writer.hpp>
#include <asperity/dem/observe/cycle_work.hpp>
#include <asperity/dem/observe/energy_budget.hpp>
#include <asperity/dem/scenario/piston_damper.hpp>
#include <asperity/dem/scenario/piston_damper_material.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

using namespace asperity;
using namespace asperity::dem;
using Clock = std::chrono::steady_clock;
using Model = scenario::PistonDamperModel;
using Piston = scenario::PistonDamperSimulation<Model>;

namespace {

struct Options {
    std::string preset = "seed";
    scenario::PistonDamperGeometry geometry;
    scenario::AdhesivePowderMaterial material;
    double dt = scenario::AdhesivePowderMaterial::seed_time_step;
    double amplitude = 50e-6; ///< A [m] (ours: the seed gives none)
    double frequency = 700.0; ///< f [Hz] (the seed's)
    std::size_t cycles = 6, discard = 2;
    std::size_t threads = 1, seed = 1;
};

void apply_demo(Options& o) {
    o.geometry.cell_width = 5;
    o.geometry.hole_radius = 120e-6;
    o.geometry.chamber_height = 300e-6;
    o.amplitude = 40e-6;
    o.dt = 8e-9;
    o.cycles = 4;
    o.discard = 1;
}

nlohmann::json identity_of(const Options& o) {
    const auto& g = o.geometry;
    const auto& m = o.material;
    return {{"preset", o.preset},
            {"wall_diameter", g.wall_diameter},
            {"cell_width", g.cell_width},
            {"hole_radius", g.hole_radius},
            {"chamber_height", g.chamber_height},
            {"particle_diameter", g.particle_diameter},
            {"density", g.density},
            {"solid_fraction", g.solid_fraction},
            {"gamma_a", m.advancing_release_rate},
            {"gamma_r", m.receding_release_rate},
            {"mu", m.friction_coefficient},
            {"dt", o.dt},
            {"amplitude", o.amplitude},
            {"frequency", o.frequency},
            {"discard", o.discard},
            {"threads", o.threads},
            {"seed", o.seed}};
}

/// The budget at the step that closed each cycle (and at the start): the conserved sum and the
/// dissipation so far [J], offset across a restart.
struct RunState {
    nlohmann::json identity;
    std::vector<double> cycle_work;        ///< CycleWork checkpoint state
    std::vector<double> total, dissipated; ///< at cycle boundaries [J]
    double dissipated_offset = 0.0;        ///< dissipation before the restart [J]
    std::vector<double> t, x, force;       ///< CSV samples
};

double dissipated(const observe::EnergyTotals& e) {
    return e.damping + e.friction + e.adhesion_hysteresis;
}

std::string run_file(const std::string& checkpoint) {
    return checkpoint + ".run";
}

void save_run(const std::string& path, const Piston& sim, const RunState& s,
              const observe::CycleWork& work) {
    io::save_checkpoint(path, sim);
    const nlohmann::json j = {{"identity", s.identity},
                              {"step", sim.step_count()},
                              {"cycle_work", work.checkpoint_state()},
                              {"total", s.total},
                              {"dissipated", s.dissipated},
                              {"t", s.t},
                              {"x", s.x},
                              {"force", s.force}};
    examples::write_file_atomically(run_file(path), j.dump());
}

void load_run(const std::string& path, RunState& s) {
    std::ifstream in(run_file(path));
    if (!in)
        throw FileError("cannot read '" + run_file(path) +
                        "' (the run state written with the checkpoint)");
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& [key, value] : s.identity.items())
        if (!j["identity"].contains(key) || j["identity"][key] != value) {
            std::string option = key;
            std::replace(option.begin(), option.end(), '_', '-');
            throw InvalidParameter("--" + option + " (must equal the restarted run's " +
                                       (j["identity"].contains(key) ? j["identity"][key].dump()
                                                                    : std::string("none")) +
                                       ")",
                                   value.is_number() ? value.get<double>() : 0.0,
                                   "the value of the checkpointed run");
        }
    s.cycle_work = j["cycle_work"].get<std::vector<double>>();
    s.total = j["total"].get<std::vector<double>>();
    s.dissipated = j["dissipated"].get<std::vector<double>>();
    s.t = j["t"].get<std::vector<double>>();
    s.x = j["x"].get<std::vector<double>>();
    s.force = j["force"].get<std::vector<double>>();
}

template <class T>
void preset_value(const CLI::App& app, const char* option, T& value, T preset) {
    if (app.count(option) == 0)
        value = preset;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Piston damper with an adhesive micro-powder (seed ch. 4, Figs 4.8-4.10): force "
                 "on an oscillating disc with a hole and the energy dissipated per cycle (SI)"};
    Options o;
    auto& g = o.geometry;
    auto& m = o.material;
    std::string csv, png, time_png, vtk_dir, checkpoint, restart;
    std::size_t sample_every = 0, vtk_every = 0;
    bool json = false, quiet = false;
    app.add_option("--preset", o.preset,
                   "seed (10 x 10 wall particles of 100 um, 1787 free particles at 0.45, dt 2 ns, "
                   "6 cycles: 8e9 particle-steps) or demo (5 x 5, 280 particles, dt 8 ns, 4 "
                   "cycles: 2e8 particle-steps, under a minute on an idle core); explicit "
                   "options override it")
        ->check(CLI::IsMember({"seed", "demo"}));
    app.add_option("--solid-fraction", g.solid_fraction,
                   "solid fraction of the free particles in the free volume, (0, 0.6] (0.45)");
    app.add_option("--cell-width", g.cell_width, "wall particles per side of the cell (10)")
        ->check(examples::Count);
    app.add_option("--wall-diameter", g.wall_diameter, "disc particle diameter d_w [m] (1e-4)");
    app.add_option("--hole-radius", g.hole_radius, "least clear radius of the hole [m] (2.5e-4)");
    app.add_option("--chamber-height", g.chamber_height,
                   "height of each chamber, disc face to end wall [m] (5e-4)");
    app.add_option("--particle-diameter", g.particle_diameter,
                   "free particle diameter [m] (8e-5, Table 4.1)");
    app.add_option("--density", g.density, "density of all particles [kg/m^3] (2700)");
    app.add_option("--gamma-a", m.advancing_release_rate, "Gamma_a [J/m^2] on loading (0.32)");
    app.add_option("--gamma-r", m.receding_release_rate, "Gamma_r [J/m^2] on unloading (3.2)");
    app.add_option("--mu", m.friction_coefficient, "friction coefficient (0.3)");
    app.add_option("--dt", o.dt, "time step [s] (Table 4.1: 2e-9)");
    app.add_option("--amplitude", o.amplitude, "disc amplitude A [m] (5e-5)");
    app.add_option("--frequency", o.frequency, "disc frequency f [Hz] (700)");
    app.add_option("--cycles", o.cycles, "cycles to run (6)")->check(examples::PositiveCount);
    app.add_option("--discard", o.discard, "leading cycles left out of the results (2)")
        ->check(examples::Count);
    app.add_option("--sample-every", sample_every,
                   "steps between CSV/plot samples (0: 400 per cycle)")
        ->check(examples::Count);
    app.add_option("--threads", o.threads, "force-loop threads (1)")
        ->check(examples::PositiveCount);
    app.add_option("--seed", o.seed, "lattice-site seed (mt19937_64) (1)")->check(examples::Count);
    app.add_option("--csv", csv, "time series: t, x, F on the disc, F / disc area")
        ->check(examples::OutputFile);
    app.add_option("--png", png, "PNG of force per disc area vs disc position (Fig 4.9)")
        ->check(examples::OutputFile);
    app.add_option("--time-png", time_png, "PNG of disc position and force vs time (Fig 4.8)")
        ->check(examples::OutputFile);
    app.add_option("--vtk", vtk_dir, "write VTK snapshots (ParaView) into this directory")
        ->check(CLI::ExistingDirectory);
    app.add_option("--vtk-every", vtk_every, "samples between VTK snapshots (0: 10 per cycle)")
        ->check(examples::Count);
    app.add_option("--checkpoint", checkpoint,
                   "checkpoint FILE (and FILE.run) at the end of every cycle")
        ->check(examples::OutputFile);
    app.add_option("--restart", restart,
                   "resume the run saved in this checkpoint (same options; --cycles may grow)")
        ->check(CLI::ExistingFile);
    app.add_flag("--json", json, "print one JSON line of results on stdout");
    app.add_flag("--quiet", quiet, "no progress line on stderr");
    CLI11_PARSE(app, argc, argv);

    if (o.preset == "demo") {
        Options demo;
        apply_demo(demo);
        preset_value(app, "--cell-width", g.cell_width, demo.geometry.cell_width);
        preset_value(app, "--hole-radius", g.hole_radius, demo.geometry.hole_radius);
        preset_value(app, "--chamber-height", g.chamber_height, demo.geometry.chamber_height);
        preset_value(app, "--amplitude", o.amplitude, demo.amplitude);
        preset_value(app, "--dt", o.dt, demo.dt);
        preset_value(app, "--cycles", o.cycles, demo.cycles);
        preset_value(app, "--discard", o.discard, demo.discard);
    }
    examples::OutputWrites writes("piston");
    try {
        check::positive("--dt", o.dt, "s");
        check::positive("--frequency", o.frequency, "Hz");
        if (!(o.discard < o.cycles))
            throw InvalidParameter("--discard", static_cast<double>(o.discard),
                                   "[0, " + std::to_string(o.cycles - 1) + "] (below --cycles)");
        const double period = 1.0 / o.frequency;
        const double steps_per_cycle = period / o.dt;
        if (steps_per_cycle < 20.0)
            throw InvalidParameter("--dt", o.dt,
                                   "(0, " + std::to_string(period / 20.0) +
                                       "] s: at least 20 steps per cycle");
        if (sample_every == 0)
            sample_every = std::max<std::size_t>(1, std::size_t(steps_per_cycle / 400.0));
        if (vtk_every == 0)
            vtk_every = std::max<std::size_t>(
                1, std::size_t(steps_per_cycle / 10.0 / static_cast<double>(sample_every)));

        std::mt19937_64 random(o.seed);
        auto [store, cell] = scenario::piston_damper_layout(g, random);
        RunState state;
        state.identity = identity_of(o);
        if (!restart.empty()) {
            load_run(restart, state);
            store = io::load_checkpoint_particles(restart);
        }
        SimulationConfig config;
        config.time_step = o.dt;
        config.threads = o.threads;
        config.time_step_check = TimeStepCheck::rayleigh(store, m.elastic());
        Piston sim = scenario::make_piston_damper<Model>(
            std::move(store), cell, scenario::piston_damper_table(m), config,
            0.1 * g.particle_diameter, o.amplitude, o.frequency);
        observe::CycleWork work(period, o.discard);
        if (!restart.empty()) {
            io::restore_checkpoint(restart, sim);
            work.restore_checkpoint_state(state.cycle_work);
            state.dissipated_offset = state.dissipated.back();
        }
        const std::size_t n_all = sim.particles().owned_count();
        observe::EnergyBudget budget;
        const auto total_steps =
            static_cast<std::uint64_t>(std::ceil(static_cast<double>(o.cycles) * steps_per_cycle));
        const std::uint64_t first_step = sim.step_count();
        // The budget primes on its first step: its totals start from the step after it.
        double total_offset = 0.0;
        const auto start = Clock::now();
        auto last_progress = start;
        bool primed = false;
        while (work.completed() < o.cycles && sim.step_count() < total_steps + 2) {
            budget.step(sim);
            const double t = sim.time(), x = scenario::disc_position(sim);
            const double f = scenario::disc_force(sim);
            const observe::EnergyTotals& e = budget.totals();
            if (!primed) {
                primed = true;
                // Conserved sum continues across a restart: stored energy now plus the
                // dissipation booked before.
                total_offset = state.dissipated_offset;
                if (state.total.empty()) {
                    state.total.push_back(e.total());
                    state.dissipated.push_back(dissipated(e));
                }
            }
            const std::size_t before = work.completed();
            work.add(t, x, -f);
            if (work.completed() > before) {
                state.total.push_back(e.total() + total_offset);
                state.dissipated.push_back(dissipated(e) + state.dissipated_offset);
                if (!checkpoint.empty())
                    save_run(checkpoint, sim, state, work);
            }
            if ((sim.step_count() - 1) % sample_every == 0) {
                state.t.push_back(t);
                state.x.push_back(x);
                state.force.push_back(f);
                if (!vtk_dir.empty() && state.t.size() % vtk_every == 0)
                    writes.attempt([&] {
                        char name[32];
                        std::snprintf(name, sizeof name, "piston_%06zu.vtk", state.t.size());
                        io::write_vtk(std::filesystem::path(vtk_dir) / name, sim.particles(),
                                      sim.time());
                    });
            }
            const auto now = Clock::now();
            if (!quiet && now - last_progress >= std::chrono::seconds(1)) {
                last_progress = now;
                const double elapsed = std::chrono::duration<double>(now - start).count();
                const double done = static_cast<double>(sim.step_count() - first_step);
                const double left =
                    static_cast<double>(total_steps) - static_cast<double>(sim.step_count());
                std::fprintf(stderr,
                             "piston: elapsed %.1f s, t = %.4g s, cycles %zu/%zu, %.3g "
                             "particle-steps/s, ETA %.0f s\n",
                             elapsed, t, work.completed(), o.cycles,
                             static_cast<double>(n_all) * done / elapsed,
                             left > 0 ? elapsed * left / done : 0.0);
            }
        }
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        const double steps_run = static_cast<double>(sim.step_count() - first_step);

        // Budget over the kept cycles: boundary k of state.total is the start of cycle k.
        const auto kept = work.cycles();
        double loop = 0.0, budget_work = 0.0, budget_dissipation = 0.0;
        for (std::size_t k = o.discard; k < work.completed(); ++k) {
            budget_work += state.total[k + 1] - state.total[k];
            budget_dissipation += state.dissipated[k + 1] - state.dissipated[k];
        }
        for (double w : kept)
            loop += w;
        const double n_kept = static_cast<double>(kept.size());
        const double area = cell.disc_area;

        if (!csv.empty())
            writes.attempt([&] {
                std::vector<examples::Series> cols{{"x_m", state.t, state.x},
                                                   {"force_N", state.t, state.force},
                                                   {"force_per_area_Pa", state.t, {}}};
                for (double f : state.force)
                    cols[2].y.push_back(f / area);
                examples::write_file_atomically(csv, examples::csv_text("time_s", cols));
            });
        const double kept_from = work.cycle_start(o.discard);
        if (!png.empty())
            writes.attempt([&] {
                examples::Series loop_series{"kept cycles", {}, {}};
                for (std::size_t i = 0; i < state.t.size(); ++i)
                    if (state.t[i] >= kept_from) {
                        loop_series.x.push_back(1e6 * state.x[i]);
                        loop_series.y.push_back(-state.force[i] / area);
                    }
                if (!examples::plot_png(png, "Drive force per disc area vs disc position",
                                        "disc position [um]", "force / area [Pa]", {loop_series}))
                    std::fprintf(stderr, "piston: gnuplot unavailable, no %s\n", png.c_str());
            });
        if (!time_png.empty())
            writes.attempt([&] {
                examples::Series xs{"disc position [um]", state.t, {}},
                    fs{"drive force / area [kPa]", state.t, {}};
                for (std::size_t i = 0; i < state.t.size(); ++i) {
                    xs.y.push_back(1e6 * state.x[i]);
                    fs.y.push_back(-1e-3 * state.force[i] / area);
                }
                if (!examples::plot_png(time_png, "Disc position and force (700 Hz in the seed)",
                                        "time [s]", "x [um], F/A [kPa]", {xs, fs}))
                    std::fprintf(stderr, "piston: gnuplot unavailable, no %s\n", time_png.c_str());
            });

        const double mean = work.mean();
        const double per_cycle_budget = n_kept > 0 ? budget_work / n_kept : std::nan("");
        const auto number = [](double v) {
            return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
        };
        const nlohmann::json out = {
            {"energy_per_cycle", number(mean)},
            {"energy_per_cycle_spread", number(work.spread())},
            {"budget_dissipation_per_cycle",
             number(n_kept > 0 ? budget_dissipation / n_kept : std::nan(""))},
            {"budget_work_per_cycle", number(per_cycle_budget)},
            {"stored_change_per_cycle",
             number(n_kept > 0 ? (budget_work - budget_dissipation) / n_kept : std::nan(""))},
            {"agreement", number(std::abs(loop - budget_work) / std::abs(loop))},
            {"cycles", kept.size()},
            {"cycles_run", work.completed()},
            {"solid_fraction", cell.solid_fraction},
            {"particles", cell.free_particles},
            {"disc_particles", cell.disc_particles},
            {"hole_clear_radius", cell.hole_clear_radius},
            {"disc_area", area},
            {"amplitude", o.amplitude},
            {"frequency", o.frequency},
            {"dt", o.dt},
            {"rayleigh_fraction", o.dt / config.time_step_check.reference},
            {"particle_steps_per_second",
             number(seconds > 0 ? static_cast<double>(n_all) * steps_run / seconds : 0.0)},
            {"wall_seconds", seconds},
            {"preset", o.preset},
            {"threads", o.threads}};
        std::cout << (json ? out.dump() : out.dump(2)) << std::endl;
    } catch (const std::exception& e) {
        std::cerr << "piston: " << e.what() << '\n';
        return 1;
    }
    return writes.exit_code();
}
