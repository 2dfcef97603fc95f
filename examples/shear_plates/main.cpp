// examples/shear_plates: granular viscosity between sheared parallel plates (ch. 3 §§II.B, VI;
// Fig 3.6 left). Two plates of 20 x 4 wall particles (1.5 mm), periodic in x and y, 800 free
// particles (1.2 mm +-5 %, 7900 kg/m^3) poured between them and settled; the top plate then
// slides at 12 cm/s and is free along z under its weight. Over the steady window: the shear
// stress on the top plate, the velocity profile and its linearity, the shear rate, the
// effective viscosity stress / shear rate, and whether the window is steady (no trend).
//   shear_plates --preset demo --mu 0.5 --json
//   shear_plates --preset seed --mu 0.1 --csv mu01.csv --checkpoint mu01.ckpt
//   shear_plates --preset seed --mu 0.1 --csv mu01.csv --checkpoint mu01.ckpt --restart mu01.ckpt
#include "example_support.hpp"
#include "shear_model.hpp"

#include <asperity/dem/io/checkpoint.hpp>
#include <asperity/dem/io/vtk_writer.hpp>
#include <asperity/dem/observe/steady_state.hpp>
#include <asperity/dem/observe/velocity_profile.hpp>
#include <asperity/dem/scenario/settle.hpp>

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
#include <sstream>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::examples::shear;
using Clock = std::chrono::steady_clock;

namespace {

/// One record: the stress averaged over its steps, the rest at its last step.
struct Record {
    double time = 0.0;       ///< since the shear started [s]
    double strain = 0.0;     ///< relative plate displacement / settled gap [-]
    double stress = 0.0;     ///< mean shear stress on the top plate over the record [Pa]
    double top = 0.0;        ///< top plate surface height [m]
    double shear_rate = 0.0; ///< instantaneous slope of v_x(z) [1/s]
};

/// What a restart needs besides the simulation: written next to the checkpoint as FILE.run.
struct RunState {
    nlohmann::json identity;
    scenario::SettleResult settling;
    double settled_top = 0.0;        ///< top surface when the shear started [m]
    double shear_time = 0.0;         ///< simulated time when the shear started [s]
    double shear_displacement = 0.0; ///< relative plate displacement then [m]
    std::vector<Record> records;
    observe::VelocityProfile profile;
    explicit RunState(std::size_t bins) : profile(bins) {}
};

nlohmann::json identity_of(const Options& o) {
    const auto& g = o.geometry;
    return {{"preset", o.preset},
            {"wall_diameter", g.wall_diameter},
            {"wall_length", g.wall_length},
            {"wall_width", g.wall_width},
            {"particles", g.particles},
            {"particle_diameter", g.particle_diameter},
            {"polydispersity", g.polydispersity},
            {"density", g.density},
            {"fill_fraction", g.fill_fraction},
            {"kn", o.kn},
            {"kd", o.kd},
            {"kt", o.kt},
            {"mu", o.mu},
            {"mu_wall", o.mu_wall},
            {"dt", o.dt},
            {"top_speed", o.top_speed},
            {"bottom_speed", o.bottom_speed},
            {"normal_load", o.normal_load},
            {"discard", o.discard},
            {"record_every", o.record_every},
            {"bins", o.bins},
            {"blocks", o.blocks},
            {"settle_ratio", o.settle_ratio},
            {"settle_max_steps", o.settle_max_steps},
            {"threads", o.threads},
            {"seed", o.seed}};
}

std::string option_name(std::string key) {
    std::replace(key.begin(), key.end(), '_', '-');
    return key;
}

std::string run_file(const std::string& checkpoint) {
    return checkpoint + ".run";
}

void save_run(const std::string& checkpoint, const Cell& sim, const RunState& s) {
    io::save_checkpoint(checkpoint, sim);
    nlohmann::json j;
    j["identity"] = s.identity;
    j["settling"] = {s.settling.settled, s.settling.ratio, s.settling.steps, s.settling.quenches};
    j["settled_top"] = s.settled_top;
    j["shear_time"] = s.shear_time;
    j["shear_displacement"] = s.shear_displacement;
    j["step"] = sim.step_count();
    nlohmann::json rows = nlohmann::json::array();
    for (const Record& r : s.records)
        rows.push_back({r.time, r.strain, r.stress, r.top, r.shear_rate});
    j["records"] = rows;
    j["profile"] = s.profile.state();
    examples::write_file_atomically(run_file(checkpoint), j.dump());
}

void load_run(const std::string& checkpoint, RunState& s) {
    std::ifstream in(run_file(checkpoint));
    if (!in)
        throw FileError("cannot read '" + run_file(checkpoint) +
                        "' (the run state written with the checkpoint)");
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const auto& [key, value] : s.identity.items())
        if (!j["identity"].contains(key) || j["identity"][key] != value)
            throw InvalidParameter("--" + option_name(key) + " (must equal the restarted run's " +
                                       (j["identity"].contains(key) ? j["identity"][key].dump()
                                                                    : std::string("none")) +
                                       ")",
                                   value.is_number() ? value.get<double>() : 0.0,
                                   "the value of the checkpointed run");
    const auto& st = j["settling"];
    s.settling = {st[0].get<bool>(), st[1].get<double>(), st[2].get<std::size_t>(),
                  st[3].get<std::size_t>()};
    s.settled_top = j["settled_top"].get<double>();
    s.shear_time = j["shear_time"].get<double>();
    s.shear_displacement = j["shear_displacement"].get<double>();
    for (const auto& r : j["records"])
        s.records.push_back({r[0].get<double>(), r[1].get<double>(), r[2].get<double>(),
                             r[3].get<double>(), r[4].get<double>()});
    s.profile.restore(j["profile"].get<std::vector<double>>());
}

/// "label: elapsed, simulated time, strain, particle-steps/s, ETA" on stderr, every second.
class Progress {
public:
    explicit Progress(bool on) : on_(on), start_(Clock::now()), last_(start_) {}
    void shear(double t, double strain, double pps, double done_fraction) {
        if (!due())
            return;
        const double elapsed = seconds();
        const double eta = done_fraction > 0 ? elapsed * (1.0 / done_fraction - 1.0) : 0.0;
        std::fprintf(stderr,
                     "shear_plates: shearing %.0f%%, elapsed %.1f s, t = %.4g s, strain %.3g, "
                     "%.3g particle-steps/s, ETA %.0f s\n",
                     100.0 * done_fraction, elapsed, t, strain, pps, eta);
    }
    void settle(std::size_t steps, double ratio, double t) {
        if (due())
            std::fprintf(stderr,
                         "shear_plates: settling, elapsed %.1f s, t = %.4g s, %zu steps, "
                         "kinetic/potential %.3g\n",
                         seconds(), t, steps, ratio);
    }
    double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

private:
    bool due() {
        const auto now = Clock::now();
        if (!on_ || now - last_ < std::chrono::seconds(1))
            return false;
        last_ = now;
        return true;
    }
    bool on_;
    Clock::time_point start_, last_;
};

template <class T>
void preset_value(const CLI::App& app, const char* option, T& value, T preset) {
    if (app.count(option) == 0)
        value = preset;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Sheared parallel plates (seed ch. 3, Fig 3.6): shear stress, velocity profile, "
                 "shear rate and effective viscosity of a granular bed (SI units)"};
    Options o;
    auto& g = o.geometry;
    std::string csv, profile_png, stress_png, vtk_dir, checkpoint, restart;
    std::size_t checkpoint_every = 1000, vtk_every = 0;
    bool json = false, quiet = false;
    app.add_option("--preset", o.preset,
                   "seed (the seed's contacts, dt 2e-7 s, 0.5 s + 2 s of shear) or demo "
                   "(contacts 1000 x softer, dt 3.2e-6 s, 0.3 s + 0.6 s: minutes); explicit "
                   "options override it")
        ->check(CLI::IsMember({"seed", "demo"}));
    app.add_option("--particles", g.particles, "free particles (800)")
        ->check(examples::PositiveCount);
    app.add_option("--particle-diameter", g.particle_diameter, "mean free diameter d [m]");
    app.add_option("--polydispersity", g.polydispersity,
                   "d uniform in d (1 +- p), p in [0, 0.5) (0.05)");
    app.add_option("--wall-diameter", g.wall_diameter, "wall-particle diameter d_w [m] (1.5e-3)");
    app.add_option("--wall-length", g.wall_length, "wall particles along x (20)")
        ->check(examples::PositiveCount);
    app.add_option("--wall-width", g.wall_width, "wall particles along y (4)")
        ->check(examples::PositiveCount);
    app.add_option("--density", g.density, "density of all particles [kg/m^3] (7900)");
    app.add_option("--fill-fraction", g.fill_fraction,
                   "solid fraction of the loose column poured in, (0, 0.45] (0.25)");
    app.add_option("--kn", o.kn, "Hertz K_n [N m^-3/2] of two mean free particles (3.1)");
    auto* kd = app.add_option("--kd", o.kd,
                              "viscoelastic K_d [N s m^-3/2] of two mean free particles (3.1)");
    auto* restitution =
        app.add_option("--restitution", o.restitution,
                       "instead of --kd: normal restitution e in (0, 1) of two mean free "
                       "particles colliding head-on at the plates' relative speed (K_d from a "
                       "simulated collision)");
    app.add_option("--kt", o.kt, "history-spring k_t [N/m] (3.2)");
    app.add_option("--mu", o.mu, "free-free friction coefficient mu (0.5)");
    app.add_option("--mu-wall", o.mu_wall, "wall-free friction coefficient (0.5)");
    app.add_option("--dt", o.dt, "time step [s]");
    app.add_option("--top-speed", o.top_speed, "top plate speed along x [m/s] (0.12)");
    app.add_option("--bottom-speed", o.bottom_speed, "bottom plate speed along x [m/s] (0)");
    app.add_option("--normal-load", o.normal_load,
                   "downward force on the top plate besides its weight [N] (0)");
    app.add_option("--discard", o.discard, "shearing before the steady window [s]");
    app.add_option("--sample", o.sample, "steady window [s]");
    app.add_option("--record-every", o.record_every, "steps per record (stress averaged)")
        ->check(examples::PositiveCount);
    app.add_option("--bins", o.bins, "velocity-profile bins across the gap (12)")
        ->check(examples::PositiveCount);
    app.add_option("--blocks", o.blocks, "blocks of the steady-state test (10)")
        ->check(examples::PositiveCount);
    app.add_option("--settle-ratio", o.settle_ratio,
                   "settled when kinetic < ratio x sum m g (z - z_floor) (1e-6)");
    app.add_option("--settle-max-steps", o.settle_max_steps, "give up settling after this")
        ->check(examples::PositiveCount);
    app.add_option("--threads", o.threads, "force-loop threads (1)")
        ->check(examples::PositiveCount);
    app.add_option("--seed", o.seed, "insertion seed (mt19937_64) (1)")->check(examples::Count);
    app.add_option("--csv", csv, "time series: time, strain, stress, top, shear rate")
        ->check(examples::OutputFile);
    app.add_option("--profile-png", profile_png, "PNG of the mean velocity profile v_x(z)")
        ->check(examples::OutputFile);
    app.add_option("--stress-png", stress_png, "PNG of the shear stress against time")
        ->check(examples::OutputFile);
    app.add_option("--vtk", vtk_dir, "write VTK snapshots (ParaView) into this directory")
        ->check(CLI::ExistingDirectory);
    app.add_option("--vtk-every", vtk_every, "records between VTK snapshots (0: 20 per run)")
        ->check(examples::Count);
    app.add_option("--checkpoint", checkpoint,
                   "checkpoint FILE (and FILE.run), every --checkpoint-every records and at the "
                   "end")
        ->check(examples::OutputFile);
    app.add_option("--checkpoint-every", checkpoint_every, "records between checkpoints")
        ->check(examples::PositiveCount);
    app.add_option("--restart", restart,
                   "resume the run saved in this checkpoint (same options; bit-exact)")
        ->check(CLI::ExistingFile);
    app.add_flag("--json", json, "print one JSON line of results on stdout");
    app.add_flag("--quiet", quiet, "no progress line on stderr");
    restitution->excludes(kd);
    CLI11_PARSE(app, argc, argv);

    if (o.preset == "demo") {
        Options demo;
        apply_demo(demo);
        preset_value(app, "--kn", o.kn, demo.kn);
        preset_value(app, "--kd", o.kd, demo.kd);
        preset_value(app, "--kt", o.kt, demo.kt);
        preset_value(app, "--dt", o.dt, demo.dt);
        preset_value(app, "--discard", o.discard, demo.discard);
        preset_value(app, "--sample", o.sample, demo.sample);
        preset_value(app, "--record-every", o.record_every, demo.record_every);
        preset_value(app, "--settle-max-steps", o.settle_max_steps, demo.settle_max_steps);
    }
    examples::OutputWrites writes("shear_plates");
    try {
        validate(o);
        if (o.restitution != 0.0)
            o.kd = kd_for_restitution(o, o.restitution);
        const double record_time = o.dt * static_cast<double>(o.record_every);
        const auto discard_records =
            static_cast<std::size_t>(std::llround(o.discard / record_time));
        const auto total_records =
            discard_records + static_cast<std::size_t>(std::floor(o.sample / record_time));
        if (vtk_every == 0)
            vtk_every = std::max<std::size_t>(1, total_records / 20);

        std::mt19937_64 random(o.seed);
        auto [store, cell] = scenario::shear_plates_layout(g, random);
        RunState state(o.bins);
        state.identity = identity_of(o);
        if (!restart.empty()) {
            load_run(restart, state);
            store = io::load_checkpoint_particles(restart);
        }
        const SimulationConfig cfg = config(o, store);
        Cell sim = scenario::make_shear_plates<Model>(std::move(store), cell, pair_table(o), cfg,
                                                      skin(o), o.normal_load);
        Progress progress(!quiet);
        const Vec3 gravity = cfg.gravity;
        if (!restart.empty()) {
            io::restore_checkpoint(restart, sim);
            std::ifstream in(run_file(restart));
            const auto step = nlohmann::json::parse(in)["step"].get<std::uint64_t>();
            if (step != sim.step_count())
                throw FileError("'" + run_file(restart) + "' is of step " + std::to_string(step) +
                                ", the checkpoint of step " + std::to_string(sim.step_count()) +
                                " (written apart)");
        } else {
            // Pour: the loose column and the top plate fall for 1.5 free-fall times, then the
            // bed settles (settle.hpp: quenched until it stays below the ratio on its own).
            const double fall = std::sqrt(2.0 * (cell.top_surface - cell.bottom_surface) / 9.81);
            sim.run(static_cast<std::size_t>(1.5 * fall / o.dt));
            scenario::SettleCriterion c;
            c.ratio = o.settle_ratio;
            c.check_every = std::max<std::size_t>(100, static_cast<std::size_t>(0.005 / o.dt));
            c.max_steps = std::max(o.settle_max_steps, c.check_every);
            state.settling = scenario::settle(sim, gravity, cell.bottom_surface, c,
                                              [&](std::size_t steps, double ratio) {
                                                  progress.settle(steps, ratio, sim.time());
                                              });
            scenario::start_shear(sim, o.top_speed, o.bottom_speed);
            state.settled_top = scenario::top_surface(sim, cell);
            state.shear_time = sim.time();
            state.shear_displacement = scenario::plate_displacement(sim);
            if (!checkpoint.empty())
                save_run(checkpoint, sim, state);
        }
        const double gap = state.settled_top - cell.bottom_surface;
        const std::size_t n_all = sim.particles().owned_count();
        const auto timer = Clock::now();
        std::size_t steps_here = 0;
        while (state.records.size() < total_records) {
            double stress = 0.0;
            for (std::size_t k = 0; k < o.record_every; ++k) {
                sim.step();
                stress += scenario::shear_stress(sim, cell);
            }
            steps_here += o.record_every;
            Record r;
            r.time = sim.time() - state.shear_time;
            r.strain = (scenario::plate_displacement(sim) - state.shear_displacement) / gap;
            r.stress = stress / static_cast<double>(o.record_every);
            r.top = scenario::top_surface(sim, cell);
            r.shear_rate = observe::shear_rate(sim.particles(), cell.bottom_surface, r.top);
            if (state.records.size() >= discard_records)
                state.profile.sample(sim.particles(), cell.bottom_surface, r.top);
            state.records.push_back(r);
            const std::size_t done = state.records.size();
            if (!vtk_dir.empty() && done % vtk_every == 0)
                writes.attempt([&] {
                    char name[32];
                    std::snprintf(name, sizeof name, "shear_%06zu.vtk", done);
                    io::write_vtk(std::filesystem::path(vtk_dir) / name, sim.particles(),
                                  sim.time());
                });
            if (!checkpoint.empty() && (done % checkpoint_every == 0 || done == total_records))
                save_run(checkpoint, sim, state);
            const double seconds = std::chrono::duration<double>(Clock::now() - timer).count();
            progress.shear(r.time, r.strain,
                           seconds > 0 ? static_cast<double>(n_all * steps_here) / seconds : 0.0,
                           static_cast<double>(done) / static_cast<double>(total_records));
        }
        const double shear_seconds = std::chrono::duration<double>(Clock::now() - timer).count();

        std::vector<double> stress, rate, top;
        for (std::size_t i = discard_records; i < state.records.size(); ++i) {
            stress.push_back(state.records[i].stress);
            rate.push_back(state.records[i].shear_rate);
            top.push_back(state.records[i].top);
        }
        const observe::SteadyWindow stress_window = observe::steady_window(stress, o.blocks);
        const observe::SteadyWindow rate_window = observe::steady_window(rate, o.blocks);
        const observe::SteadyWindow top_window = observe::steady_window(top, o.blocks);
        const observe::Viscosity eta = observe::effective_viscosity(stress_window, rate_window);
        const observe::LineFit fit = state.profile.fit();

        if (!csv.empty())
            writes.attempt([&] {
                examples::Series t{"time", {}, {}};
                std::vector<examples::Series> cols{{"strain", {}, {}},
                                                   {"stress_Pa", {}, {}},
                                                   {"top_surface_m", {}, {}},
                                                   {"shear_rate_per_s", {}, {}},
                                                   {"steady_window", {}, {}}};
                for (std::size_t i = 0; i < state.records.size(); ++i) {
                    const Record& r = state.records[i];
                    const double values[] = {r.strain, r.stress, r.top, r.shear_rate,
                                             i >= discard_records ? 1.0 : 0.0};
                    for (std::size_t c = 0; c < cols.size(); ++c) {
                        cols[c].x.push_back(r.time);
                        cols[c].y.push_back(values[c]);
                    }
                }
                examples::write_file_atomically(csv, examples::csv_text("time_s", cols));
            });
        if (!profile_png.empty())
            writes.attempt([&] {
                examples::Series measured{"measured", {}, {}}, line{"linear fit", {}, {}};
                for (const auto& b : state.profile.bins())
                    if (b.samples > 0) {
                        measured.x.push_back(b.v_x);
                        measured.y.push_back(1e3 * b.z);
                        line.x.push_back(fit.intercept + fit.slope * b.z);
                        line.y.push_back(1e3 * b.z);
                    }
                if (!examples::plot_png(profile_png, "Mean velocity profile (steady window)",
                                        "v_x [m/s]", "z [mm]", {measured, line}))
                    std::fprintf(stderr, "shear_plates: gnuplot unavailable, no %s\n",
                                 profile_png.c_str());
            });
        if (!stress_png.empty())
            writes.attempt([&] {
                examples::Series s{"shear stress on the top plate", {}, {}},
                    mean{"steady-window mean", {}, {}};
                for (std::size_t i = 0; i < state.records.size(); ++i) {
                    s.x.push_back(state.records[i].time);
                    s.y.push_back(state.records[i].stress);
                }
                mean.x = {state.records[discard_records].time, state.records.back().time};
                mean.y = {eta.stress, eta.stress};
                if (!examples::plot_png(stress_png, "Shear stress", "time since shear start [s]",
                                        "stress [Pa]", {s, mean}))
                    std::fprintf(stderr, "shear_plates: gnuplot unavailable, no %s\n",
                                 stress_png.c_str());
            });

        const double shear_steps = static_cast<double>(steps_here);
        const nlohmann::json out = {
            {"stress", eta.stress},
            {"stress_error", eta.stress_error},
            {"shear_rate", eta.shear_rate},
            {"shear_rate_error", eta.shear_rate_error},
            {"viscosity", eta.viscosity},
            {"viscosity_error", eta.viscosity_error},
            {"linearity", fit.r_squared},
            {"profile_shear_rate", fit.slope},
            {"nominal_shear_rate", (o.top_speed - o.bottom_speed) / gap},
            {"dilatancy", top_window.mean - state.settled_top},
            {"gap", gap},
            {"steady", stress_window.steady},
            {"stress_drift", stress_window.drift},
            {"stress_drift_error", stress_window.drift_error},
            {"strain", state.records.back().strain},
            {"simulated_time", state.records.back().time},
            {"particles", g.particles},
            {"wall_particles", n_all - g.particles},
            {"particle_steps_per_second",
             shear_seconds > 0 && shear_steps > 0
                 ? nlohmann::json(static_cast<double>(n_all) * shear_steps / shear_seconds)
                 : nlohmann::json(nullptr)},
            {"wall_seconds", progress.seconds()},
            {"settling",
             {{"settled", state.settling.settled},
              {"ratio", state.settling.ratio},
              {"steps", state.settling.steps},
              {"quenches", state.settling.quenches}}},
            {"mu", o.mu},
            {"mu_wall", o.mu_wall},
            {"preset", o.preset},
            {"threads", o.threads},
            {"kd", o.kd}};
        if (json) {
            std::cout << out.dump() << std::endl;
        } else {
            std::cout << out.dump(2) << std::endl;
        }
    } catch (const std::exception& e) {
        std::cerr << "shear_plates: " << e.what() << '\n';
        return 1;
    }
    return writes.exit_code();
}
