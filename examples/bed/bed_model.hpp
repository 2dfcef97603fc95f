#pragma once
// The settled bed of examples/bed, shared with its peer benchmark (benchmarks/dem/bed_peer.cpp):
// the model (identical to benchmarks/peers/in.bed), the simulation types, the timing of a run
// and its results. Not part of the library.
//
// Model: d = 1.2 mm, rho = 7900 kg/m^3, Hertz K_n = 3.44e9 N m^-3/2 and viscoelastic
// K_d = 380 N s m^-3/2 for two equal spheres, history spring k_t = 4.34e5 N/m, mu = 0.5,
// gravity, periodic in x and y, flat wall at zlo with R* = R, m* = m, dt = 2e-7 s, Verlet skin
// 0.12 mm checked every step.
#include "example_support.hpp"

#include <asperity/dem/contact.hpp>
#include <asperity/dem/contact/damping/viscoelastic.hpp>
#include <asperity/dem/contact/tangential/history_spring.hpp>
#include <asperity/dem/engine.hpp>
#include <asperity/dem/observe/solid_fraction.hpp>
#include <asperity/dem/wall/plane_wall.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

namespace asperity::examples::bed {

using namespace asperity::dem;

inline constexpr double diameter = 1.2e-3;
inline constexpr double density = 7900.0;
inline constexpr double k_n = 3.44e9;   // N m^-3/2, pair of equal spheres
inline constexpr double k_d = 380.0;    // N s m^-3/2, pair of equal spheres
inline constexpr double k_t = 4.34e5;   // N/m
inline constexpr double dt = 2e-7;      // s
inline constexpr double skin = 0.12e-3; // m
inline constexpr double g = 9.81;       // m/s^2, along -z

// As LAMMPS's fix nve/sphere: no orientations (nothing here reads them), and no contact energy
// sums (LAMMPS sums pair energies only on thermo steps; this program reports none).
using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
using Integration = VelocityVerlet<OrientationUpdate::none>;
using BedSimulation =
    Simulation<Model, VerletList, Integration, Periodic<Axis::x, Axis::y>, PlaneWall>;

// LAMMPS's granular hertz and viscoelastic coefficients scale as sqrt(R*) and m* sqrt(R*): the
// same deck gives the wall contact (R* = R, m* = m) K_n sqrt(2) and K_d 2 sqrt(2) of the pair
// values. Type 0 = spheres, type 1 = the wall. `softening` divides K_n and k_t, and K_d by its
// square root, which keeps the damping ratio K_d / sqrt(K_n m) and so the restitution.
inline TypePairTable<Model::params> bed_params(double mu, double softening = 1.0) {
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

/// The run's configuration; `k_wall` is the stiffest (wall) contact's K_n of the time-step check.
inline SimulationConfig bed_config(double time_step, std::size_t threads, double k_wall,
                                   const ParticleStore& p, bool with_gravity) {
    SimulationConfig c;
    c.time_step = time_step;
    c.gravity = with_gravity ? Vec3(0, 0, -g) : Vec3::Zero();
    c.threads = threads;
    c.track_energy = false;
    // Reference: t_c / 15 of the stiffest (wall) contact at 0.5 m/s. The LAMMPS deck's dt sits
    // at ~0.75 of it, above the default warning: warn only above 1.
    c.time_step_check = TimeStepCheck::hertz_stiffness(p, k_wall, 0.5);
    c.time_step_check.warn_fraction = 1.0;
    c.time_step_check.reject_fraction = 1.5;
    return c;
}

/// Steel spheres at rest at the inserted positions and radii (insert::random_sequential, ...).
template <class Spheres>
ParticleStore steel_spheres(const Spheres& spheres) {
    ParticleStore store;
    store.reserve(spheres.size());
    for (const auto& s : spheres) {
        ParticleSpec spec;
        spec.radius = s.radius;
        spec.density = density;
        spec.position = s.position;
        store.add(spec);
    }
    return store;
}

/// The box of a bed: periodic in x and y, the wall at lo.z().
struct Box {
    Vec3 lo, hi;
};

/// The bed of the real model (dt, full stiffness) on `threads` force-loop threads.
inline BedSimulation make_bed(ParticleStore p, const Box& box, double mu, std::size_t threads) {
    const SimulationConfig config = bed_config(dt, threads, k_n * std::sqrt(2.0), p, true);
    return BedSimulation(std::move(p), bed_params(mu), config,
                         Periodic<Axis::x, Axis::y>(box.lo, box.hi), VerletList(skin),
                         PlaneWall(box.lo, Vec3::UnitZ(), 1));
}

/// What a run reports (the JSON keys of the same names).
struct Metrics {
    /// N S / wall time of the S timed steps, after 1000 untimed warm-up steps (as LAMMPS's
    /// "Loop time" after its warm-up run), excluding I/O and set-up; none without timed steps.
    std::optional<double> particle_steps_per_second;
    /// Mechanical contacts per particle after the run, a wall contact counting once.
    double contacts_per_particle = 0;
    /// The simulation's memory (Simulation::bytes()) per particle.
    double bytes_per_particle = 0;
    /// Solid fraction of the slab from 2 d above the wall to 2 d below the free surface; none
    /// for a bed less than 4 d deep (no such slab).
    std::optional<double> solid_fraction;
    /// Kinetic energy (translation and rotation) over the potential energy m g z above the wall:
    /// near 0 for a settled bed; none where there is no gravity.
    std::optional<double> kinetic_to_potential;
};

/// Counts the contacts in mechanical contact during one observed step.
struct ContactCounter {
    std::size_t pairs = 0, walls = 0;
    template <class R>
    void on_contact(const ContactRecord<R>& c) {
        if (!c.result.normal.in_contact)
            return;
        (c.wall < 0 ? pairs : walls) += 1;
    }
};

/// Times `steps` steps (after 1000 warm-up steps; nothing when steps == 0), then counts the
/// contacts in one more step.
template <class Sim>
Metrics time_steps(Sim& sim, std::size_t steps, bool progress) {
    Metrics m;
    if (steps > 0) {
        sim.run(1000); // warm-up, untimed
        ProgressLine line("stepping", static_cast<double>(steps), progress);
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

/// Times a bed (time_steps) and measures its solid fraction and kinetic-to-potential ratio.
inline Metrics run_bed(BedSimulation& sim, const Box& box, std::size_t steps, bool progress) {
    Metrics m = time_steps(sim, steps, progress);
    const ParticleStore& p = sim.particles();
    const double top = observe::free_surface_height(p);
    const double area = (box.hi.x() - box.lo.x()) * (box.hi.y() - box.lo.y());
    const double lo = box.lo.z() + 2 * diameter, hi = top - 2 * diameter;
    if (hi > lo)
        m.solid_fraction = observe::slab_solid_fraction(p, lo, hi, area);
    double potential = 0.0;
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
        potential += p.mass(i) * g * (p.position(i).z() - box.lo.z());
    m.kinetic_to_potential = sim.kinetic_energy() / potential;
    return m;
}

/// The results line: the metrics (absent values as null), n, steps and threads.
inline nlohmann::json results(const Metrics& m, std::size_t n, std::size_t steps,
                              std::size_t threads) {
    const auto or_null = [](const std::optional<double>& v) {
        return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    };
    nlohmann::json out;
    out["particle_steps_per_second"] = or_null(m.particle_steps_per_second);
    out["contacts_per_particle"] = m.contacts_per_particle;
    out["bytes_per_particle"] = m.bytes_per_particle;
    out["solid_fraction"] = or_null(m.solid_fraction);
    out["kinetic_to_potential"] = or_null(m.kinetic_to_potential);
    out["n"] = n;
    out["steps"] = steps;
    out["threads"] = threads;
    return out;
}

} // namespace asperity::examples::bed
