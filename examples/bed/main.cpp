// examples/bed: a settled bed of 1.2 mm steel spheres on a flat wall (Hertz + viscoelastic
// damping + history spring, the model of bed_model.hpp), timed over a number of steps.
//   bed --settle --n 3400 --steps 20000             pour and settle N spheres, then time S steps
//   bed --data settled_bed_3400.data --steps 20000  time a bed settled elsewhere (LAMMPS data)
//   bed --settle --n 3400 --steps 0 --write-data bed.data   settle once, keep the bed
// Prints particle-steps per second, contacts per particle, the solid fraction, the
// kinetic-to-potential energy ratio and the memory per particle (bed_model.hpp, Metrics).
// benchmarks/dem/bed_peer.cpp runs the same bed against LAMMPS and across thread counts.
#include "bed_model.hpp"
#include "example_support.hpp"

#include <asperity/dem/insert/box_region.hpp>
#include <asperity/dem/insert/monodisperse.hpp>
#include <asperity/dem/insert/random_sequential.hpp>
#include <asperity/dem/io/lammps_data_reader.hpp>
#include <asperity/dem/io/lammps_data_writer.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::examples::bed;

namespace {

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
    std::mt19937_64 random(seed);
    insert::InsertionOptions options;
    options.period = Vec3(side, side, 0.0);
    const auto spheres = insert::random_sequential(
        insert::BoxRegion(Vec3(0, 0, 0.1 * diameter), Vec3(side, side, height)),
        insert::Monodisperse(diameter), n, {}, random, options);
    ParticleStore store = steel_spheres(spheres);
    const double softening = 1000.0;
    const Periodic<Axis::x, Axis::y> boundary(box.lo, box.hi);
    const SimulationConfig soft_config =
        bed_config(3e-6, threads, k_n * std::sqrt(2.0) / softening, store, true);
    BedSimulation soft(std::move(store), bed_params(mu, softening), soft_config, boundary,
                       VerletList(skin), PlaneWall(box.lo, Vec3::UnitZ(), 1));
    Drag drag{5.0};
    const double fall_time = std::sqrt(2.0 * height / g);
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
    // Into the periodic box (the engine wraps only at neighbour rebuilds), so that the bed
    // written with --write-data has every atom inside the box, as LAMMPS requires.
    for (auto& x : settled.positions())
        boundary.wrap(x);
    return settled;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"A settled bed of 1.2 mm steel spheres (Hertz + viscoelastic damping + history "
                 "spring) on a flat wall: particle-steps per second, contacts per particle, "
                 "solid fraction, energy ratio and memory per particle"};
    std::size_t n = 3400, steps = 20000, threads = 1;
    bool settle = false, json = false;
    double mu = 0.5;
    std::uint64_t seed = 1;
    std::string data_file, write_data;
    auto* n_option = app.add_option("--n", n, "with --settle: number of spheres to pour")
                         ->check(examples::PositiveCount);
    app.add_option("--steps", steps, "timed steps after 1000 warm-up steps (0: no timing)")
        ->check(examples::Count);
    app.add_option("--threads", threads, "force-loop threads")->check(examples::PositiveCount);
    auto* settle_flag = app.add_flag("--settle", settle, "pour N spheres in 20 d x 20 d, settle");
    auto* data_option =
        app.add_option("--data", data_file, "start from this LAMMPS data file (atom style sphere)")
            ->check(CLI::ExistingFile);
    app.add_option("--mu", mu, "friction coefficient");
    auto* seed_option = app.add_option("--seed", seed, "with --settle: insertion seed (mt19937_64)")
                            ->check(examples::Count);
    app.add_option("--write-data", write_data,
                   "write the bed before the timed steps as a LAMMPS data file (to time it again "
                   "with --data, or in LAMMPS)")
        ->check(examples::OutputFile);
    app.add_flag("--json", json, "print one JSON line of results on stdout");
    settle_flag->excludes(data_option);
    n_option->excludes(data_option);
    seed_option->excludes(data_option);
    CLI11_PARSE(app, argc, argv);
    if (!settle && data_file.empty()) {
        std::cerr << "bed: give --settle or --data FILE (see --help)\n";
        return 2;
    }
    const bool progress = true;
    try {
        Box box;
        ParticleStore store;
        if (settle) {
            // The settled bed takes ~350 bytes per sphere (bytes_per_particle).
            examples::check_fits_in_memory("--n", static_cast<double>(n), 300.0);
            store = pour_and_settle(n, mu, seed, threads, box, progress);
        } else {
            const io::LammpsData data = io::read_lammps_data(data_file);
            if (data.atoms.empty())
                throw std::invalid_argument("--data " + data_file + ": the file has no atoms");
            for (const io::LammpsAtom& a : data.atoms)
                if (a.type != 1) // type 2 would be the wall's (bed_model.hpp)
                    throw std::invalid_argument(
                        "--data " + data_file + ": atom-ID " + std::to_string(a.id) + " has type " +
                        std::to_string(a.type) + "; the bed has one type, 1");
            data.add_to(store);
            box = {data.lo, data.hi};
        }
        if (!write_data.empty())
            io::write_lammps_data(write_data, io::LammpsData::from(store, box.lo, box.hi));
        BedSimulation sim = make_bed(std::move(store), box, mu, threads);
        const Metrics m = run_bed(sim, box, steps, progress);
        if (!m.solid_fraction)
            std::cerr << "bed: warning: the bed is less than 4 diameters deep, so it has no slab "
                         "2 d clear of the wall and of the free surface: solid_fraction is null\n";
        const nlohmann::json out = results(m, sim.particles().owned_count(), steps, threads);
        std::cout << (json ? out.dump() : out.dump(2)) << std::endl;
    } catch (const std::exception& e) {
        std::cerr << "bed: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
