// bed_peer: the settled bed of examples/bed (bed_model.hpp) as benchmarks/peers/run.sh times it
// against LAMMPS (in.bed, in.gas), plus the benchmark-only cases:
//   bed_peer --data settled_bed_30600.data --replicate 3 --steps 300    a bed tiled 3 x 3
//   bed_peer --gas --n 30600 --steps 2000 [--write-data gas.data]      flowing case, phi = 0.3
//   bed_peer --data F --threads 2 --steps 500 --compare-threads 100    1 against 2 threads
// Prints the JSON keys of examples/bed; with --compare-threads both speeds and the speed-up.
#include "bed_model.hpp"
#include "example_support.hpp"

#include <asperity/dem/insert/box_region.hpp>
#include <asperity/dem/insert/lattice.hpp>
#include <asperity/dem/io/lammps_data_reader.hpp>
#include <asperity/dem/io/lammps_data_writer.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <vector>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::examples::bed;

namespace {

using GasSimulation =
    Simulation<Model, VerletList, Integration, Periodic<Axis::x, Axis::y, Axis::z>>;

// Periodic cube at phi = 0.3 (a simple cubic lattice of m^3 >= n sites: random sequential
// insertion jams near 0.38 and gets slow well before), random velocities of 0.5 m/s rms per
// axis, no gravity. Returns the store and the cube's side.
ParticleStore granular_gas(std::size_t n, std::uint64_t seed, double& side) {
    side = std::cbrt(static_cast<double>(n) * std::numbers::pi / 6 * std::pow(diameter, 3) / 0.3);
    const auto sites = static_cast<std::size_t>(std::ceil(std::cbrt(double(n)) - 1e-9));
    std::mt19937_64 random(seed);
    const auto spheres =
        insert::cubic_lattice(insert::BoxRegion(Vec3::Zero(), Vec3::Constant(side)),
                              side / static_cast<double>(sites), 0.5 * diameter, n);
    ParticleStore store = steel_spheres(spheres);
    for (ParticleStore::Index i = 0; i < store.owned_count(); ++i)
        for (int k = 0; k < 3; ++k)
            store.velocity(i)[k] = 0.5 * insert::detail::standard_normal(random);
    return store;
}

// One thread against `threads` threads on two copies of one system, in alternating rounds of
// `steps` steps each (1 first in even rounds, `threads` first in odd ones), after 1000 warm-up
// steps of each. On a shared host whose speed moves within seconds, separate runs minutes apart
// compare badly; two rounds a fraction of a second apart see the same host. The speed-up is the
// median of the rounds' ratios. The one-thread copy runs on the calling thread: pin it (e.g.
// OMP_PROC_BIND=true OMP_PLACES=cores) to compare the same core in every round. On a VM, let the
// idle thread spin through the one-thread rounds (OMP_WAIT_POLICY=active): a halted vCPU comes
// back slow. Returns both speeds (particle-steps/s over all rounds) and the per-round speed-up.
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

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"The settled bed of examples/bed as benchmarks/peers/run.sh times it against "
                 "LAMMPS: a bed from a data file (tiled laterally), a granular gas, or 1 "
                 "against N threads in alternating rounds"};
    std::size_t n = 30600, steps = 2000, threads = 1, rounds = 0;
    int replicate = 1;
    bool gas = false, json = false;
    double mu = 0.5;
    std::uint64_t seed = 1;
    std::string data_file, write_data;
    auto* data_option =
        app.add_option("--data", data_file, "start from this LAMMPS data file (atom style sphere)")
            ->check(CLI::ExistingFile);
    auto* gas_flag = app.add_flag("--gas", gas, "flowing case: a granular gas at phi = 0.3");
    app.add_option("--n", n, "with --gas: number of spheres")
        ->check(examples::PositiveCount)
        ->needs(gas_flag);
    app.add_option("--seed", seed, "with --gas: velocity seed (mt19937_64)")
        ->check(examples::Count)
        ->needs(gas_flag);
    app.add_option("--replicate", replicate, "with --data: tile the bed K x K laterally")
        ->check(CLI::Range(1, 1000))
        ->needs(data_option);
    app.add_option("--steps", steps, "timed steps after 1000 warm-up steps (0: no timing)")
        ->check(examples::Count);
    app.add_option("--threads", threads, "force-loop threads")->check(examples::PositiveCount);
    app.add_option("--mu", mu, "friction coefficient");
    app.add_option("--write-data", write_data,
                   "write the initial configuration as a LAMMPS data file (for the peer run)")
        ->check(examples::OutputFile);
    app.add_option("--compare-threads", rounds,
                   "time 1 and --threads threads on two copies, alternating this many rounds of "
                   "--steps steps each; prints both speeds and the median per-round speed-up")
        ->check(examples::Count);
    app.add_flag("--json", json, "print one JSON line of results on stdout");
    gas_flag->excludes(data_option);
    CLI11_PARSE(app, argc, argv);
    if (!gas && data_file.empty()) {
        std::cerr << "bed_peer: give --gas or --data FILE (see --help)\n";
        return 2;
    }
    if (rounds > 0 && steps == 0) {
        std::cerr << "bed_peer: --compare-threads needs --steps > 0 (the steps of each round)\n";
        return 2;
    }
    const bool progress = true;
    const auto print = [json](const nlohmann::json& out) {
        std::cout << (json ? out.dump() : out.dump(2)) << std::endl;
        return 0;
    };
    try {
        if (gas) {
            double side = 0;
            ParticleStore store = granular_gas(n, seed, side);
            if (!write_data.empty())
                io::write_lammps_data(
                    write_data, io::LammpsData::from(store, Vec3::Zero(), Vec3::Constant(side)));
            const auto make = [&](std::size_t t, ParticleStore p) {
                const SimulationConfig config = bed_config(dt, t, k_n * std::sqrt(2.0), p, false);
                return GasSimulation(
                    std::move(p), bed_params(mu), config,
                    Periodic<Axis::x, Axis::y, Axis::z>(Vec3::Zero(), Vec3::Constant(side)),
                    VerletList(skin));
            };
            if (rounds > 0)
                return print(compare_threads(make, store, threads, steps, rounds, progress));
            GasSimulation sim = make(threads, std::move(store));
            Metrics m = time_steps(sim, steps, progress);
            m.solid_fraction = 0.3; // no gravity: no potential energy, kinetic_to_potential null
            return print(results(m, sim.particles().owned_count(), steps, threads));
        }
        io::LammpsData data = io::read_lammps_data(data_file);
        if (replicate > 1) {
            examples::check_fits_in_memory(
                "--replicate", static_cast<double>(data.atoms.size()) * replicate * replicate,
                300.0 + sizeof(io::LammpsAtom));
            data = data.replicated(replicate, replicate, 1);
        }
        ParticleStore store;
        data.add_to(store);
        const Box box{data.lo, data.hi};
        if (!write_data.empty())
            io::write_lammps_data(write_data, io::LammpsData::from(store, box.lo, box.hi));
        const auto make = [&](std::size_t t, ParticleStore p) {
            return make_bed(std::move(p), box, mu, t);
        };
        if (rounds > 0)
            return print(compare_threads(make, store, threads, steps, rounds, progress));
        BedSimulation sim = make(threads, std::move(store));
        const Metrics m = run_bed(sim, box, steps, progress);
        return print(results(m, sim.particles().owned_count(), steps, threads));
    } catch (const std::exception& e) {
        std::cerr << "bed_peer: " << e.what() << '\n';
        return 1;
    }
}
