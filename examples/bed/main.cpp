// examples/bed: the whole-program settled-bed benchmark of issue 3.
//   bed --n 3400 --steps 20000 --settle            pour and settle N spheres, then time S steps
//   bed --data settled_bed_3400.data --steps 20000 time a bed settled elsewhere (LAMMPS)
//   bed --gas --n 3400 --steps 20000               flowing case: granular gas, phi = 0.3
//   bed --data F --threads 2 --steps 500 --compare-threads 100   1 against 2 threads, alternating
// Model (identical to benchmarks/peers/in.bed): d = 1.2 mm, rho = 7900 kg/m^3, Hertz
// K_n = 3.44e9 N m^-3/2 and viscoelastic K_d = 380 N s m^-3/2 for two equal spheres, history
// spring k_t = 4.34e5 N/m, mu = 0.5, gravity, periodic in x and y, flat wall at zlo with
// R* = R, m* = m, dt = 2e-7 s, Verlet skin 0.12 mm checked every step.
// particle_steps_per_second = N S / wall time of the S timed steps, after 1000 untimed
// warm-up steps (as LAMMPS's "Loop time" after its warm-up run), excluding I/O and set-up.
#include "example_support.hpp"

#include <asperity/dem/contact.hpp>
#include <asperity/dem/contact/damping/viscoelastic.hpp>
#include <asperity/dem/contact/tangential/history_spring.hpp>
#include <asperity/dem/engine.hpp>
#include <asperity/dem/insert/box_region.hpp>
#include <asperity/dem/insert/lattice.hpp>
#include <asperity/dem/insert/monodisperse.hpp>
#include <asperity/dem/insert/random_sequential.hpp>
#include <asperity/dem/io/lammps_data_reader.hpp>
#include <asperity/dem/io/lammps_data_writer.hpp>
#include <asperity/dem/observe/contact_census.hpp>
#include <asperity/dem/observe/solid_fraction.hpp>
#include <asperity/dem/wall/plane_wall.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>

using namespace asperity;
using namespace asperity::dem;

namespace {

constexpr double diameter = 1.2e-3;
constexpr double density = 7900.0;
constexpr double k_n = 3.44e9;   // N m^-3/2, pair of equal spheres
constexpr double k_d = 380.0;    // N s m^-3/2, pair of equal spheres
constexpr double k_t = 4.34e5;   // N/m
constexpr double dt = 2e-7;      // s
constexpr double skin = 0.12e-3; // m
const Vec3 gravity(0, 0, -9.81);

// As LAMMPS's fix nve/sphere: no orientations (nothing here reads them), and no contact energy
// sums (LAMMPS sums pair energies only on thermo steps; this program reports none).
using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
using Integration = VelocityVerlet<OrientationUpdate::none>;
using BedSimulation =
    Simulation<Model, VerletList, Integration, Periodic<Axis::x, Axis::y>, PlaneWall>;
using GasSimulation =
    Simulation<Model, VerletList, Integration, Periodic<Axis::x, Axis::y, Axis::z>>;

// LAMMPS's granular hertz and viscoelastic coefficients scale as sqrt(R*) and m* sqrt(R*): the
// same deck gives the wall contact (R* = R, m* = m) K_n sqrt(2) and K_d 2 sqrt(2) of the pair
// values. Type 0 = spheres, type 1 = the wall. `softening` divides K_n and k_t, and K_d by its
// square root, which keeps the damping ratio K_d / sqrt(K_n m) and so the restitution.
TypePairTable<Model::params> bed_params(double mu, double softening) {
    auto entry = [&](double kn, double kd) {
        Model::params p;
        p.normal = Hertz::from_stiffness(kn / softening);
        p.damping = Viscoelastic::from_coefficient(kd / std::sqrt(softening));
        p.tangential = HistorySpring::from_stiffness(k_t / softening, mu);
        p.limit_damping = false; // LAMMPS granular does not limit damping by default
        return p;
    };
    TypePairTable<Model::params> table(2);
    table.set(0, 0, entry(k_n, k_d));
    table.set(0, 1, entry(k_n * std::sqrt(2.0), k_d * 2.0 * std::sqrt(2.0)));
    table.set(1, 1, entry(k_n, k_d)); // never used (walls do not touch walls)
    return table;
}

SimulationConfig bed_config(double time_step, std::size_t threads, double k_wall,
                            const ParticleStore& p, bool with_gravity) {
    SimulationConfig c;
    c.time_step = time_step;
    c.gravity = with_gravity ? gravity : Vec3::Zero();
    c.threads = threads;
    c.track_energy = false;
    // Reference: t_c / 15 of the stiffest (wall) contact at 0.5 m/s. The benchmark's dt is the
    // LAMMPS deck's and sits at ~0.75 of it, above the default warning: warn only above 1.
    c.time_step_check = TimeStepCheck::hertz_stiffness(p, k_wall, 0.5);
    c.time_step_check.warn_fraction = 1.0;
    c.time_step_check.reject_fraction = 1.5;
    return c;
}

struct Drag {          // transient viscous drag while settling: F = -rate m v
    double rate = 0.0; // [1/s]
    void add_forces(ParticleStore& p, double) const {
        for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
            if (p.is_free(i)) {
                p.force(i) -= rate * p.mass(i) * p.velocity(i);
                p.torque(i) -= rate * p.inertia(i) * p.angular_velocity(i);
            }
    }
};

struct Box {
    Vec3 lo, hi;
};

// Pours n spheres by random sequential insertion into a loose column (phi ~ 0.2) above the
// wall, lets them fall and settle with softened contacts (K/1000, dt 3e-6: t_c/20) and a drag
// (5 /s while falling, 300 /s for 20 ms), then stiffens them to the real model in three
// stages of 3000 steps with a drag of 1000 /s. Returns the settled store.
ParticleStore pour_and_settle(std::size_t n, double mu, std::uint64_t seed, std::size_t threads,
                              Box& box, bool progress) {
    const double side = 20 * diameter;
    const double height = std::max(4.0 * diameter, n * (std::numbers::pi / 6) * diameter *
                                                       diameter * diameter / (0.2 * side * side));
    box = {Vec3::Zero(), Vec3(side, side, 1.2 * height + 2 * diameter)};
    std::mt19937_64 g(seed);
    insert::InsertionOptions options;
    options.period = Vec3(side, side, 0.0);
    const auto spheres = insert::random_sequential(
        insert::BoxRegion(Vec3(0, 0, 0.1 * diameter), Vec3(side, side, height)),
        insert::Monodisperse(diameter), n, {}, g, options);
    ParticleStore store;
    store.reserve(n);
    for (const auto& s : spheres) {
        ParticleSpec spec;
        spec.radius = s.radius;
        spec.density = density;
        spec.position = s.position;
        store.add(spec);
    }
    const double softening = 1000.0;
    const Periodic<Axis::x, Axis::y> boundary(box.lo, box.hi);
    const SimulationConfig soft_config =
        bed_config(3e-6, threads, k_n * std::sqrt(2.0) / softening, store, true);
    BedSimulation soft(std::move(store), bed_params(mu, softening), soft_config, boundary,
                       VerletList(skin), PlaneWall(box.lo, Vec3::UnitZ(), 1));
    Drag drag{5.0};
    const double fall_time = std::sqrt(2.0 * height / 9.81);
    const auto phase = [&](double duration, double rate) {
        drag.rate = rate;
        const auto steps = static_cast<std::size_t>(duration / soft.time_step());
        examples::ProgressLine line("settling", static_cast<double>(steps), progress);
        for (std::size_t s = 0; s < steps; ++s) {
            soft.step(drag);
            line.update(static_cast<double>(s + 1));
        }
    };
    phase(2.0 * fall_time, 5.0);
    phase(0.02, 300.0);
    // Stiffen in steps of 10 (each releases only ~(10)^{5/3} x the stored energy of the softer
    // contacts, which the drag removes), at dt = 2e-7 s x softening^{2/5} (t_c ~ K^{-2/5}).
    ParticleStore settled = soft.particles();
    for (const double s : {100.0, 10.0, 1.0}) {
        const double step = dt * std::pow(s, 0.4);
        const SimulationConfig config =
            bed_config(step, threads, k_n * std::sqrt(2.0) / s, settled, true);
        BedSimulation stage(std::move(settled), bed_params(mu, s), config, boundary,
                            VerletList(skin), PlaneWall(box.lo, Vec3::UnitZ(), 1));
        drag.rate = 1000.0;
        for (int k = 0; k < 3000; ++k)
            stage.step(drag);
        settled = stage.particles();
    }
    return settled;
}

struct Metrics {
    std::optional<double> particle_steps_per_second;
    double contacts_per_particle = 0, bytes_per_particle = 0, solid_fraction = 0,
           kinetic_to_potential = 0;
};

// Counts the contacts in mechanical contact during one observed step.
struct ContactCounter {
    std::size_t pairs = 0, walls = 0;
    template <class R>
    void on_contact(const ContactRecord<R>& c) {
        if (!c.result.normal.in_contact)
            return;
        (c.wall < 0 ? pairs : walls) += 1;
    }
};

template <class Sim>
Metrics time_steps(Sim& sim, std::size_t steps, bool progress) {
    Metrics m;
    if (steps > 0) {
        sim.run(1000); // warm-up, untimed
        examples::ProgressLine line("stepping", static_cast<double>(steps), progress);
        const std::size_t chunk = std::max<std::size_t>(1, steps / 20);
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t done = 0; done < steps;) {
            const std::size_t now = std::min(chunk, steps - done);
            sim.run(now);
            done += now;
            line.update(static_cast<double>(done));
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        m.particle_steps_per_second = static_cast<double>(sim.particles().owned_count()) *
                                      static_cast<double>(steps) / seconds;
    }
    ContactCounter counter;
    sim.step(counter);
    const double n = static_cast<double>(sim.particles().owned_count());
    m.contacts_per_particle = static_cast<double>(2 * counter.pairs + counter.walls) / n;
    m.bytes_per_particle = static_cast<double>(sim.bytes()) / n;
    return m;
}

// One thread against `threads` threads on two copies of one system, in alternating rounds of
// `steps` steps each (1 first in even rounds, `threads` first in odd ones), after 1000 warm-up
// steps of each. On a shared host whose speed moves within seconds, separate runs minutes apart
// compare badly; two rounds a fraction of a second apart see the same host. The speed-up is the
// median of the rounds' ratios. The one-thread copy runs on the calling thread: pin it (e.g.
// OMP_PROC_BIND=true OMP_PLACES=cores) to compare the same core in every round. On a VM, let the
// idle thread spin through the one-thread rounds (OMP_WAIT_POLICY=active): on the README's VM
// the multi-thread round after a halted vCPU ran slow (README, Performance). Returns the JSON
// results: both speeds (particle-steps/s over all rounds) and the per-round speed-up.
template <class Make>
nlohmann::json compare_threads(const Make& make, const ParticleStore& store, std::size_t threads,
                               std::size_t steps, std::size_t rounds, bool progress) {
    auto one = make(1, store);
    auto many = make(threads, store);
    one.run(1000);
    many.run(1000);
    const auto seconds = [steps](auto& sim) {
        const auto start = std::chrono::steady_clock::now();
        sim.run(steps);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    std::vector<double> ratios;
    double one_total = 0, many_total = 0;
    examples::ProgressLine line("alternating", static_cast<double>(rounds), progress);
    for (std::size_t r = 0; r < rounds; ++r) {
        double t_one = 0, t_many = 0;
        if (r % 2 == 0) {
            t_one = seconds(one);
            t_many = seconds(many);
        } else {
            t_many = seconds(many);
            t_one = seconds(one);
        }
        one_total += t_one;
        many_total += t_many;
        ratios.push_back(t_one / t_many);
        line.update(static_cast<double>(r + 1));
    }
    std::ranges::sort(ratios);
    const std::size_t h = rounds / 2;
    const std::size_t n = one.particles().owned_count();
    const double n_steps =
        static_cast<double>(n) * static_cast<double>(steps) * static_cast<double>(rounds);
    nlohmann::json out;
    out["particle_steps_per_second"] = n_steps / many_total;
    out["one_thread_particle_steps_per_second"] = n_steps / one_total;
    out["speedup_median"] = rounds % 2 ? ratios[h] : 0.5 * (ratios[h - 1] + ratios[h]);
    out["speedup_min"] = ratios.front();
    out["speedup_max"] = ratios.back();
    out["n"] = n;
    out["steps"] = steps;
    out["rounds"] = rounds;
    out["threads"] = threads;
    return out;
}

// The results: one line with --json, else indented.
int print_results(const nlohmann::json& out, bool json) {
    std::cout << (json ? out.dump() : out.dump(2)) << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Settled-bed benchmark (issue 3): time the Hertz + viscoelastic + history "
                 "spring bed of 1.2 mm steel spheres"};
    std::size_t n = 3400, steps = 20000, threads = 1, rounds = 0;
    int replicate = 1;
    bool settle = false, gas = false, json = false;
    double mu = 0.5;
    std::uint64_t seed = 1;
    std::string data_file, write_data;
    app.add_option("--n", n, "number of spheres to pour (--settle) or put in the gas (--gas)");
    app.add_option("--steps", steps, "timed steps after 1000 warm-up steps (0: no timing)");
    app.add_option("--threads", threads, "force-loop threads")->check(CLI::PositiveNumber);
    auto* settle_flag = app.add_flag("--settle", settle, "pour N spheres in 20 d x 20 d, settle");
    auto* data_option =
        app.add_option("--data", data_file, "start from this LAMMPS data file (sphere)");
    auto* gas_flag = app.add_flag("--gas", gas, "flowing case: granular gas at phi = 0.3");
    app.add_option("--replicate", replicate, "with --data: tile the bed K x K laterally")
        ->check(CLI::PositiveNumber);
    app.add_option("--mu", mu, "friction coefficient");
    app.add_option("--seed", seed, "insertion seed (mt19937_64)");
    app.add_option("--write-data", write_data,
                   "write the initial configuration as a LAMMPS data file (for the peer run)");
    app.add_option("--compare-threads", rounds,
                   "time 1 and --threads threads on two copies, alternating this many rounds of "
                   "--steps steps each; prints both speeds and the median per-round speed-up");
    app.add_flag("--json", json, "print one JSON line of results on stdout");
    settle_flag->excludes(data_option)->excludes(gas_flag);
    gas_flag->excludes(data_option);
    CLI11_PARSE(app, argc, argv);
    if (!settle && !gas && data_file.empty()) {
        std::cerr << "bed: give --settle, --gas or --data FILE (see --help)\n";
        return 2;
    }
    if (rounds > 0 && steps == 0) {
        std::cerr << "bed: --compare-threads needs --steps > 0 (the steps of each round)\n";
        return 2;
    }
    const bool progress = true;
    try {
        Metrics m;
        std::size_t count = 0;
        if (gas) {
            // Periodic cube at phi = 0.3 (a simple cubic lattice of m^3 >= n sites: random
            // sequential insertion jams near 0.38 and gets slow well before), random velocities
            // of 0.5 m/s rms per axis, no gravity.
            const double side = std::cbrt(n * std::numbers::pi / 6 * std::pow(diameter, 3) / 0.3);
            const auto m_sites = static_cast<std::size_t>(std::ceil(std::cbrt(double(n)) - 1e-9));
            std::mt19937_64 g(seed);
            const auto spheres =
                insert::cubic_lattice(insert::BoxRegion(Vec3::Zero(), Vec3::Constant(side)),
                                      side / static_cast<double>(m_sites), 0.5 * diameter, n);
            ParticleStore store;
            for (const auto& s : spheres) {
                ParticleSpec spec;
                spec.radius = s.radius;
                spec.density = density;
                spec.position = s.position;
                for (int k = 0; k < 3; ++k)
                    spec.velocity[k] = 0.5 * insert::detail::standard_normal(g);
                store.add(spec);
            }
            if (!write_data.empty())
                io::write_lammps_data(
                    write_data, io::LammpsData::from(store, Vec3::Zero(), Vec3::Constant(side)));
            const auto make = [&](std::size_t t, ParticleStore p) {
                const SimulationConfig config = bed_config(dt, t, k_n * std::sqrt(2.0), p, false);
                return GasSimulation(
                    std::move(p), bed_params(mu, 1.0), config,
                    Periodic<Axis::x, Axis::y, Axis::z>(Vec3::Zero(), Vec3::Constant(side)),
                    VerletList(skin));
            };
            if (rounds > 0)
                return print_results(compare_threads(make, store, threads, steps, rounds, progress),
                                     json);
            GasSimulation sim = make(threads, std::move(store));
            m = time_steps(sim, steps, progress);
            count = sim.particles().owned_count();
            m.solid_fraction = 0.3;
            m.kinetic_to_potential = 0.0; // no gravity: no potential energy (null below)
        } else {
            Box box;
            ParticleStore store;
            if (settle) {
                store = pour_and_settle(n, mu, seed, threads, box, progress);
            } else {
                io::LammpsData data = io::read_lammps_data(data_file);
                if (replicate > 1)
                    data = data.replicated(replicate, replicate, 1);
                data.add_to(store);
                box = {data.lo, data.hi};
            }
            if (!write_data.empty())
                io::write_lammps_data(write_data, io::LammpsData::from(store, box.lo, box.hi));
            const auto make = [&](std::size_t t, ParticleStore p) {
                const SimulationConfig config = bed_config(dt, t, k_n * std::sqrt(2.0), p, true);
                return BedSimulation(std::move(p), bed_params(mu, 1.0), config,
                                     Periodic<Axis::x, Axis::y>(box.lo, box.hi), VerletList(skin),
                                     PlaneWall(box.lo, Vec3::UnitZ(), 1));
            };
            if (rounds > 0)
                return print_results(compare_threads(make, store, threads, steps, rounds, progress),
                                     json);
            BedSimulation sim = make(threads, std::move(store));
            m = time_steps(sim, steps, progress);
            const ParticleStore& p = sim.particles();
            count = p.owned_count();
            const double top = observe::free_surface_height(p);
            const double area = (box.hi.x() - box.lo.x()) * (box.hi.y() - box.lo.y());
            const double lo = box.lo.z() + 2 * diameter, hi = top - 2 * diameter;
            m.solid_fraction = hi > lo ? observe::slab_solid_fraction(p, lo, hi, area) : 0.0;
            double potential = 0.0;
            for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
                potential += p.mass(i) * 9.81 * (p.position(i).z() - box.lo.z());
            m.kinetic_to_potential = sim.kinetic_energy() / potential;
        }
        nlohmann::json out;
        out["particle_steps_per_second"] = m.particle_steps_per_second
                                               ? nlohmann::json(*m.particle_steps_per_second)
                                               : nlohmann::json(nullptr);
        out["contacts_per_particle"] = m.contacts_per_particle;
        out["bytes_per_particle"] = m.bytes_per_particle;
        out["solid_fraction"] = m.solid_fraction;
        out["kinetic_to_potential"] =
            gas ? nlohmann::json(nullptr) : nlohmann::json(m.kinetic_to_potential);
        out["n"] = count;
        out["steps"] = steps;
        out["threads"] = threads;
        print_results(out, json);
    } catch (const std::exception& e) {
        std::cerr << "bed: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
