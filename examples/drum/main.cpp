// examples/drum: the seed's rotating quasi-2D drum and its dynamic angle of repose (ch. 2 §IV,
// ch. 3 §§II-III), on scenario/drum.hpp and observe/angle_of_repose.hpp.
//   drum --preset demo --mu 0.5 --json                 a short soft-contact run (minutes)
//   drum --preset seed --mu 0.1 --csv a.csv --png a.png --checkpoint a.ckpt   the seed's run
// Model: Hertz K_n + viscoelastic K_d (the seed's (3.1)) + history spring k_t with Coulomb
// limit mu; --kn and --kd are the values of two mean free particles (R*_0 = d/4, m*_0 = m/2).
// K_n scales as sqrt(R* / R*_0) for every pair (Hertz from E*, so polydisperse pairs too);
// K_d is the mean pair's for every free-free pair and, for a free particle on a wall particle
// (m* = m, R*_w of d and d_w), K_d (m* / m*_0) sqrt(R*_w / R*_0), as LAMMPS's granular model
// scales it for the mean free particle.
#include "example_support.hpp"

#include <asperity/dem/contact.hpp>
#include <asperity/dem/contact/damping/viscoelastic.hpp>
#include <asperity/dem/contact/tangential/history_spring.hpp>
#include <asperity/dem/history/wall_contact_history.hpp> // checkpoint.hpp needs WallContactKey
#include <asperity/dem/io/checkpoint.hpp>
#include <asperity/dem/io/vtk_writer.hpp>
#include <asperity/dem/scenario/binary_collision.hpp>
#include <asperity/dem/scenario/drum.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <optional>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::dem::scenario;

namespace {

using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
using Drum = DrumSimulation<Model>;

struct Options {
    DrumSetup setup;
    double kn = 3.44e9, kd = 380.0, kt = 4.34e5, mu = 0.5, mu_wall = 0.5, dt = 2e-7;
    std::optional<double> restitution;
    double discard = 1.0, sample = 0.3;
    std::size_t snapshots = 250, threads = 1;
    std::uint64_t seed = 1;
    double checkpoint_every = 0.05, stop_after = 0.0;
    std::string csv, png, vtk, checkpoint, restart;
    bool json = false;
};

// Presets: seed (Table 3.1 steel, 10 rpm, 3400 particles, 1 revolution discarded, 250 snapshots
// over 0.3 revolution) and demo (contacts 1e4 x softer, dt scaled by 1e4^(2/5), a 30 mm drum
// half filled, 20 rpm, 0.3 + 0.3 revolution, 30 snapshots).
void apply_preset(Options& o, const std::string& preset) {
    if (preset != "demo")
        return;
    const double soft = 1e4;
    o.kn /= soft;
    o.kt /= soft;
    o.kd /= std::sqrt(soft);
    o.dt *= std::pow(soft, 0.4);
    o.setup.inner_diameter = 0.03;
    o.setup.particles = 800;
    o.setup.rpm = 20;
    o.discard = 0.3;
    o.sample = 0.3;
    o.snapshots = 30;
}

double mean_pair_mass(const DrumSetup& s) {
    const double d = s.particle_diameter;
    return s.density * std::numbers::pi / 6 * d * d * d / 2;
}

// K_d giving normal restitution e for two mean particles at 0.5 m/s, by bisection on the
// binary collision (scenario/binary_collision.hpp) at t_c / 1000.
double kd_for_restitution(const Options& o, double e) {
    check::in_range("restitution", e, 1e-6, 1.0);
    CollisionSetup c;
    c.radius = 0.5 * o.setup.particle_diameter;
    c.density = o.setup.density;
    c.impact_speed = 0.5;
    const double m = mean_pair_mass(o.setup), r = c.radius / 2;
    c.time_step = hertz_contact_time(m, r, 3 * o.kn / (4 * std::sqrt(r)), 0.5) / 1000;
    c.max_time = 1e4 * c.time_step;
    const auto restitution = [&](double k_d) {
        Model::params p;
        p.normal = Hertz::from_stiffness(o.kn);
        p.damping = Viscoelastic::from_coefficient(k_d);
        p.tangential = HistorySpring::from_stiffness(o.kt, 0.0);
        return simulate_collision<Model>(p, c).restitution_normal;
    };
    // grow from below to the first K_d with less than e (far larger K_d make the explicit
    // collision unstable at this dt and bounce back faster), then bisect
    double hi = 1e-6;
    for (int k = 0; k < 80 && restitution(hi) > e; ++k)
        hi *= 2;
    double lo = hi / 2;
    for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        (restitution(mid) > e ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// R* [m] of a free particle of diameter d with a partner of diameter d2 (d2 = d: the mean pair).
double effective_radius(double d, double d2) {
    return 0.25 * d * d2 / (0.5 * (d + d2));
}

// K_n of the wall pair (a mean free particle on a wall particle): K_n sqrt(R*_w / R*_0).
double wall_kn(const Options& o) {
    const double d = o.setup.particle_diameter;
    return o.kn * std::sqrt(effective_radius(d, o.setup.wall_diameter) / effective_radius(d, d));
}

TypePairTable<Model::params> pair_table(const Options& o, double kd) {
    const double d = o.setup.particle_diameter;
    const double r0 = effective_radius(d, d), rw = effective_radius(d, o.setup.wall_diameter);
    // Hertz from E* = 3 K_n / (4 sqrt(R*_0)) (1.9): K_n sqrt(R* / R*_0) for every pair.
    const double modulus = 3.0 * o.kn / (4.0 * std::sqrt(r0));
    auto entry = [&](double kd_pair, double mu) {
        Model::params p;
        p.normal = Hertz::from_modulus(modulus);
        p.damping = Viscoelastic::from_coefficient(kd_pair);
        p.tangential = HistorySpring::from_stiffness(o.kt, mu);
        p.limit_damping = false;
        return p;
    };
    TypePairTable<Model::params> t(2);
    t.set(0, 0, entry(kd, o.mu));
    // the wall particles do not move under forces: m* = m, twice the mean pair's m / 2
    t.set(0, 1, entry(kd * 2.0 * std::sqrt(rw / r0), o.mu_wall));
    t.set(1, 1, entry(kd, o.mu_wall)); // never used (wall particles do not touch each other)
    return t;
}

SimulationConfig config_for(const Options& o, const ParticleStore& p) {
    SimulationConfig c;
    c.time_step = o.dt;
    c.gravity = Vec3(0, 0, -o.setup.gravity);
    c.threads = o.threads;
    c.track_energy = false;
    // t_c / 15 of the stiffest (wall) contact at 0.5 m/s (time_step_check.hpp); warn above 1
    c.time_step_check = TimeStepCheck::hertz_stiffness(p, wall_kn(o), 0.5);
    c.time_step_check.warn_fraction = 1.0;
    c.time_step_check.reject_fraction = 1.5;
    return c;
}

struct ContactCounter {
    std::size_t pairs = 0, walls = 0;
    template <class R>
    void on_contact(const ContactRecord<R>& c) {
        if (c.result.normal.in_contact)
            (c.wall < 0 ? pairs : walls) += 1;
    }
};

// The run's progress that a checkpoint must carry besides the Simulation: the angles so far
// and the settling result (a JSON side file FILE.json, written atomically with the checkpoint).
struct Record {
    std::vector<double> time, angle;
    std::size_t missed = 0; // snapshots without a fittable surface
    nlohmann::json settling;
};

void save(const Options& o, const Drum& drum, const Record& r) {
    io::save_checkpoint(o.checkpoint, drum);
    const nlohmann::json j = {
        {"time", r.time}, {"angle", r.angle}, {"missed", r.missed}, {"settling", r.settling}};
    examples::write_file_atomically(o.checkpoint + ".json", j.dump());
}

Record load_record(const std::string& restart) {
    std::ifstream in(restart + ".json");
    if (!in)
        throw FileError("cannot read " + restart + ".json (written beside the checkpoint)");
    const nlohmann::json j = nlohmann::json::parse(in);
    Record r;
    r.time = j.at("time").get<std::vector<double>>();
    r.angle = j.at("angle").get<std::vector<double>>();
    r.settling = j.at("settling");
    r.missed = j.at("missed").get<std::size_t>();
    return r;
}

double block_sem(const std::vector<double>& a) { // standard error from 5 blocks
    const std::size_t blocks = 5, per = a.size() / blocks;
    if (per == 0)
        return std::nan("");
    std::vector<double> m(blocks, 0.0);
    for (std::size_t b = 0; b < blocks; ++b) {
        for (std::size_t k = 0; k < per; ++k)
            m[b] += a[b * per + k];
        m[b] /= static_cast<double>(per);
    }
    double mean = 0, var = 0;
    for (double x : m)
        mean += x / blocks;
    for (double x : m)
        var += (x - mean) * (x - mean) / (blocks - 1);
    return std::sqrt(var / blocks);
}

} // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app{"The seed's rotating quasi-2D drum of wall particles and its dynamic angle of "
                 "repose (SI units; ch. 2 §IV, ch. 3 §§II-III)"};
    std::string preset = "seed";
    app.add_option("--preset", preset,
                   "seed (the seed's parameters and run) or demo (softer "
                   "contacts, smaller drum, shorter run); options override")
        ->check(CLI::IsMember({"seed", "demo"}));
    // Parse the preset first so that explicit options override it.
    {
        CLI::App pre;
        pre.allow_extras();
        pre.set_help_flag();
        pre.add_option("--preset", preset);
        try {
            pre.parse(argc, argv);
        } catch (const CLI::ParseError&) {
        }
        apply_preset(o, preset);
    }
    DrumSetup& s = o.setup;
    app.option_defaults()->always_capture_default()->multi_option_policy(
        CLI::MultiOptionPolicy::TakeLast); // the last of a repeated option counts
    app.add_option("--diameter", s.inner_diameter, "inner (touching) drum diameter D [m]");
    app.add_option("--depth", s.depth, "periodic depth along the axis [m]");
    app.add_option("--wall-diameter", s.wall_diameter, "wall particle diameter d_w [m]");
    app.add_option("--particle-diameter", s.particle_diameter, "mean free diameter d [m]");
    app.add_option("--polydispersity", s.polydispersity, "diameters uniform in d(1 +- p), [0, 1)");
    auto* n_opt = app.add_option("--particles", s.particles, "free particles inserted");
    auto* fill_opt = app.add_option("--fill", s.fill,
                                    "fill level, fraction of D in (0, 1): insert, settle, delete "
                                    "above the level, settle again");
    fill_opt->excludes(n_opt);
    app.add_option("--rpm", s.rpm, "rotation rate [1/min], > 0");
    app.add_option("--kn", o.kn, "Hertz K_n of two mean particles [N m^-3/2] (3.1)");
    auto* kd_opt = app.add_option("--kd", o.kd,
                                  "viscoelastic K_d of two mean particles "
                                  "[N s m^-3/2] (3.1)");
    app.add_option("--restitution", o.restitution,
                   "normal restitution e in (0, 1] of two mean "
                   "particles at 0.5 m/s, instead of --kd")
        ->excludes(kd_opt);
    app.add_option("--kt", o.kt, "history spring k_t [N/m]");
    app.add_option("--mu", o.mu, "free-free friction coefficient, >= 0");
    app.add_option("--mu-wall", o.mu_wall, "free-wall friction coefficient, >= 0");
    app.add_option("--dt", o.dt, "time step [s]");
    app.add_option("--discard-revolutions", o.discard, "revolutions discarded (transient), >= 0");
    app.add_option("--sample-revolutions", o.sample, "revolutions sampled, > 0");
    app.add_option("--snapshots", o.snapshots, "configurations sampled, evenly spaced")
        ->check(examples::PositiveCount);
    app.add_option("--threads", o.threads, "force-loop threads")->check(examples::PositiveCount);
    app.add_option("--seed", o.seed, "insertion seed (mt19937_64)")->check(examples::Count);
    app.add_option("--csv", o.csv, "write the angle per snapshot (CSV)")
        ->check(examples::OutputFile);
    app.add_option("--png", o.png,
                   "plot the last surface with its fitted line, and the angle "
                   "per snapshot (PNG, FILE and FILE-angle.png)")
        ->check(examples::OutputFile);
    app.add_option("--vtk", o.vtk, "write a VTK snapshot per sampled configuration into DIR");
    app.add_option("--checkpoint", o.checkpoint,
                   "write a checkpoint (and FILE.json) every "
                   "--checkpoint-every revolutions")
        ->check(examples::OutputFile);
    app.add_option("--checkpoint-every", o.checkpoint_every, "revolutions between checkpoints");
    app.add_option("--stop-after", o.stop_after,
                   "stop (as if killed) after this many "
                   "revolutions, after a checkpoint; 0: never");
    app.add_option("--restart", o.restart, "continue the run of this checkpoint (same options)")
        ->check(CLI::ExistingFile);
    app.add_flag("--json", o.json, "print one JSON line of results on stdout");
    CLI11_PARSE(app, argc, argv);

    examples::OutputWrites writes("drum");
    try {
        using namespace asperity::check;
        validate(s);
        non_negative("mu", o.mu);
        non_negative("mu-wall", o.mu_wall);
        positive("kn", o.kn, "N m^-3/2");
        positive("kt", o.kt, "N/m");
        non_negative("kd", o.kd, "N s m^-3/2");
        positive("dt", o.dt, "s");
        non_negative("discard-revolutions", o.discard, "revolutions");
        positive("sample-revolutions", o.sample, "revolutions");
        positive("checkpoint-every", o.checkpoint_every, "revolutions");
        non_negative("stop-after", o.stop_after, "revolutions");
        if (s.fill > 0.0)
            s.particles = 2 * s.particles; // overfill by count, then cut at the level
        const double kd = o.restitution ? kd_for_restitution(o, *o.restitution) : o.kd;
        if (o.restitution)
            std::fprintf(stderr, "drum: restitution %g -> K_d = %.6g N s m^-3/2\n", *o.restitution,
                         kd);
        const auto table = pair_table(o, kd);
        const double omega = angular_speed(s.rpm);
        const double revolution = 2 * std::numbers::pi / omega;
        Record record;
        std::optional<Drum> drum;
        if (o.restart.empty()) {
            std::mt19937_64 random(o.seed);
            SettleCriterion c;
            c.max_steps = 4'000'000;
            ParticleStore probe = drum_ring_particles(s); // for the time-step reference
            insert_free_particles(probe, s, std::min<std::size_t>(s.particles, 100), random);
            random.seed(o.seed);
            const SimulationConfig config = config_for(o, probe);
            const DrumFill fill =
                fill_drum<Model>(s, table, config, c, random, [&](std::size_t steps, double ratio) {
                    std::fprintf(stderr, "settling: %zu steps, kinetic/potential %.3g\n", steps,
                                 ratio);
                });
            const auto result = [](const SettleResult& r) {
                return nlohmann::json{{"settled", r.settled},
                                      {"ratio", r.ratio},
                                      {"steps", r.steps},
                                      {"quenches", r.quenches}};
            };
            record.settling = {{"first", result(fill.first)}};
            if (fill.second) {
                record.settling["second"] = result(*fill.second);
                record.settling["removed"] = fill.removed;
            }
            record.settling["pour_steps"] = fill.pour_steps;
            drum.emplace(make_drum<Model>(fill.particles, s, table, config, omega));
        } else {
            ParticleStore p = io::load_checkpoint_particles(o.restart);
            const SimulationConfig config = config_for(o, p);
            drum.emplace(make_drum<Model>(std::move(p), s, table, config, omega));
            io::restore_checkpoint(o.restart, *drum);
            record = load_record(o.restart);
        }
        const double dt = o.dt;
        const auto step_at = [&](double revolutions) {
            return static_cast<std::uint64_t>(std::llround(revolutions * revolution / dt));
        };
        const std::uint64_t total = step_at(o.discard + o.sample);
        std::vector<std::uint64_t> samples;
        for (std::size_t k = 1; k <= o.snapshots; ++k)
            samples.push_back(step_at(o.discard + o.sample * static_cast<double>(k) /
                                                      static_cast<double>(o.snapshots)));
        const std::uint64_t every = std::max<std::uint64_t>(1, step_at(o.checkpoint_every));
        if (!o.vtk.empty())
            std::filesystem::create_directories(o.vtk);
        std::size_t free_n = 0;
        for (ParticleStore::Index i = 0; i < drum->particles().owned_count(); ++i)
            free_n += drum->particles().is_free(i);
        const auto grid = surface_grid(s);
        const auto start = std::chrono::steady_clock::now();
        const std::uint64_t first_step = drum->step_count();
        auto last_print = start;
        observe::FreeSurface last_surface;
        observe::AngleOfRepose last_fit;
        while (drum->step_count() < total) {
            drum->step();
            const std::uint64_t n = drum->step_count();
            if (std::find(samples.begin(), samples.end(), n) != samples.end()) {
                last_surface = observe::free_surface(drum->particles(), grid);
                try {
                    last_fit = observe::fit_angle_of_repose(last_surface);
                    record.time.push_back(drum->time());
                    record.angle.push_back(last_fit.angle_degrees);
                } catch (const InvalidParameter&) {
                    ++record.missed; // fewer than 2 surface points in the central part
                }
                if (!o.vtk.empty())
                    io::write_vtk(std::filesystem::path(o.vtk) /
                                      ("drum_" + std::to_string(record.angle.size()) + ".vtk"),
                                  drum->particles(), drum->time());
            }
            if (!o.checkpoint.empty() && n % every == 0) {
                save(o, *drum, record);
                if (o.stop_after > 0 && n >= step_at(o.stop_after)) {
                    std::fprintf(stderr, "drum: stopped after %.3g revolutions (--stop-after)\n",
                                 static_cast<double>(n) * dt / revolution);
                    return 0;
                }
            }
            const auto now = std::chrono::steady_clock::now();
            if (now - last_print > std::chrono::seconds(2)) {
                last_print = now;
                const double el = std::chrono::duration<double>(now - start).count();
                const double done = static_cast<double>(n - first_step);
                const double rate = static_cast<double>(free_n) * done / el;
                std::fprintf(stderr,
                             "drum: %.1f s elapsed, t = %.4f s, %.3f rev, %.3g particle-steps/s, "
                             "ETA %.0f s\n",
                             el, drum->time(), drum->time() / revolution, rate,
                             static_cast<double>(total - n) / (done / el));
            }
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        ContactCounter counter;
        drum->step(counter); // one more, observed, step for the contact count
        double mean = 0, var = 0;
        for (double a : record.angle)
            mean += a / static_cast<double>(record.angle.size());
        for (double a : record.angle)
            var += (a - mean) * (a - mean) / static_cast<double>(record.angle.size() - 1);
        const double steps_done = static_cast<double>(total - first_step);
        nlohmann::json out = {
            {"angle_of_repose_deg", mean},
            {"angle_std_deg", record.angle.size() > 1 ? std::sqrt(var) : 0.0},
            {"angle_sem_deg", block_sem(record.angle)},
            {"froude", froude(s)},
            {"particles", free_n},
            {"contacts_per_particle",
             static_cast<double>(2 * counter.pairs + counter.walls) / static_cast<double>(free_n)},
            {"particle_steps_per_second",
             seconds > 0 ? static_cast<double>(free_n) * steps_done / seconds : 0.0},
            {"snapshots", record.angle.size()},
            {"snapshots_without_surface", record.missed},
            {"settling", record.settling}};
        if (record.angle.empty())
            throw InvalidParameter("snapshots with a free surface", 0.0,
                                   "[1, inf) (is the drum filled?)");
        if (!o.csv.empty())
            writes.attempt([&] {
                examples::write_file_atomically(
                    o.csv,
                    examples::csv_text("time_s", {{"angle_deg", record.time, record.angle}}));
            });
        if (!o.png.empty())
            writes.attempt([&] {
                examples::Series line{"fit",
                                      {last_fit.x_lo, last_fit.x_hi},
                                      {last_fit.intercept + last_fit.slope * last_fit.x_lo,
                                       last_fit.intercept + last_fit.slope * last_fit.x_hi}};
                examples::plot_png(o.png, "free surface and fitted line (last snapshot)", "x [m]",
                                   "z [m]",
                                   {{"surface", last_surface.x, last_surface.height}, line});
                std::filesystem::path a(o.png);
                a.replace_filename(a.stem().string() + "-angle.png");
                examples::plot_png(a, "angle of repose per snapshot", "t [s]", "angle [deg]",
                                   {{"angle", record.time, record.angle}});
            });
        std::cout << (o.json ? out.dump() : out.dump(2)) << std::endl;
    } catch (const std::exception& e) {
        std::cerr << "drum: " << e.what() << '\n';
        return 1;
    }
    return writes.exit_code();
}
