#pragma once
// The poured binary bed of examples/mixture_census: the model, the pour, and the census of its
// contacts. Not part of the library.
//
// Model: the bed's steel spheres (examples/bed: rho = 7900 kg/m^3, Hertz K_n = 3.44e9 N m^-3/2,
// viscoelastic K_d = 380 N s m^-3/2, history spring k_t = 4.34e5 N/m) with a friction
// coefficient per type pair and a constant force of k particle weights per type pair
// (ConstantForce, chapter 3 §V), softened by `softening` (K_n and k_t / s, K_d / sqrt(s), as
// examples/bed settles; dt = 0.45 t_c/15 of a floor impact at the fall speed, more than 30 steps
// per collision): a pour counts contacts, and the contact network of a settled bed hardly
// depends on the stiffness. Periodic in x and y, a flat floor
// (mu 0.5, no constant force). Types: A = 0, B = 1, the floor 2.
#include "example_support.hpp"

#include <asperity/dem/contact.hpp>
#include <asperity/dem/contact/adhesion/constant_force.hpp>
#include <asperity/dem/contact/damping/viscoelastic.hpp>
#include <asperity/dem/contact/tangential/history_spring.hpp>
#include <asperity/dem/engine.hpp>
#include <asperity/dem/insert/binary_mixture.hpp>
#include <asperity/dem/insert/box_region.hpp>
#include <asperity/dem/insert/random_sequential.hpp>
#include <asperity/dem/observe/mixture_census.hpp>
#include <asperity/dem/wall/plane_wall.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

namespace asperity::examples::mixture {

using namespace asperity::dem;

inline constexpr double density = 7900.0; // kg/m^3
inline constexpr double k_n = 3.44e9;     // N m^-3/2, pair of equal spheres
inline constexpr double k_d = 380.0;      // N s m^-3/2
inline constexpr double k_t = 4.34e5;     // N/m
inline constexpr double g = 9.81;         // m/s^2, along -z
inline constexpr double mu_wall = 0.5;
inline constexpr std::uint32_t type_a = 0, type_b = 1, type_wall = 2;

using Model = Contact<Hertz, Viscoelastic, HistorySpring, ConstantForce>;
using BedSimulation = Simulation<Model, VerletList, VelocityVerlet<OrientationUpdate::none>,
                                 Periodic<Axis::x, Axis::y>, PlaneWall>;

/// One pour.
struct PourOptions {
    std::size_t n = 400;
    double x_a = 0.5;                                ///< number fraction of A [-]
    double diameter_a = 1.2e-3;                      ///< [m]
    double diameter_b = 1.2e-3;                      ///< [m]
    double width = 10;                               ///< box side [diameters of A]
    double mu_aa = 0.2, mu_bb = 0.05, mu_ab = 0.125; ///< friction coefficients (§V)
    double k_aa = 0, k_bb = 0, k_ab = 0; ///< constant forces [particle weights], + attracts
    double softening = 1000;             ///< >= 1
    std::size_t samples = 10;            ///< segregation-index snapshots during the pour
    std::uint64_t seed = 1;
    std::size_t threads = 1;
    bool progress = true;
};

/// The census at the end and the segregation index at the snapshots.
struct PourResult {
    observe::MixtureStatistics census;
    std::vector<std::pair<double, double>> index_over_time; ///< (t [s], s [-])
    double time = 0;                                        ///< simulated [s]
    std::size_t steps = 0;
};

/// The type-pair table: the pair's mu and k, with W the weight of a sphere of the mean of the two
/// diameters (ConstantForce: one weight for all contacts of a pair).
inline TypePairTable<Model::params> pair_table(const PourOptions& o) {
    const double weight =
        ConstantForce::particle_weight(0.5 * (o.diameter_a + o.diameter_b), density, g);
    const double s = o.softening;
    const auto entry = [&](double kn, double kd, double mu, double k) {
        Model::params p;
        p.normal = Hertz::from_stiffness(kn / s);
        p.damping = Viscoelastic::from_coefficient(kd / std::sqrt(s));
        p.tangential = HistorySpring::from_stiffness(k_t / s, mu);
        p.adhesion = ConstantForce::from_weights(k, weight);
        return p;
    };
    TypePairTable<Model::params> t(3);
    t.set(type_a, type_a, entry(k_n, k_d, o.mu_aa, o.k_aa));
    t.set(type_b, type_b, entry(k_n, k_d, o.mu_bb, o.k_bb));
    t.set(type_a, type_b, entry(k_n, k_d, o.mu_ab, o.k_ab));
    // A sphere on the floor (R* = R, m* = m): K_n sqrt 2, K_d 2 sqrt 2 of the pair (bed_model.hpp).
    const double kn_wall = k_n * std::sqrt(2.0), kd_wall = k_d * 2.0 * std::sqrt(2.0);
    t.set(type_a, type_wall, entry(kn_wall, kd_wall, mu_wall, 0.0));
    t.set(type_b, type_wall, entry(kn_wall, kd_wall, mu_wall, 0.0));
    t.set(type_wall, type_wall, entry(kn_wall, kd_wall, mu_wall, 0.0)); // never used
    return t;
}

/// Viscous drag while settling, F = -rate m v, and the census of the in-contact pairs of an
/// observed step.
struct PourObserver {
    double rate = 0.0; // [1/s]
    observe::MixtureCensus* census = nullptr;
    const ParticleStore* store = nullptr;

    void add_forces(ParticleStore& p, double) const {
        for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
            if (p.is_free(i)) {
                p.force(i) -= rate * p.mass(i) * p.velocity(i);
                p.torque(i) -= rate * p.inertia(i) * p.angular_velocity(i);
            }
    }
    void on_contact(const ContactRecord<Model::result>& c) {
        if (census == nullptr || c.wall >= 0 || !c.result.normal.in_contact)
            return;
        census->add_pair(*store->index_of(c.id_i), *store->index_of(c.id_j));
    }
};

/// The census of the current contacts (the particles' indices change with re-sorting, so the
/// type list is taken at the step it counts).
inline observe::MixtureStatistics census_now(BedSimulation& sim, PourObserver& observer) {
    observe::MixtureCensus census(sim.particles().types(), type_a, type_b);
    observer.census = &census;
    observer.store = &sim.particles();
    sim.step(observer);
    observer.census = nullptr;
    return census.statistics();
}

/// Pours n spheres of composition x_a by random sequential insertion into a loose column
/// (solid fraction 0.2) above the floor, lets them fall (drag 5 /s for two fall times) and
/// settle (drag 300 /s for 20 ms), and counts the contacts at `samples` evenly spaced times.
inline PourResult pour(const PourOptions& o) {
    const double d = o.diameter_a, d_max = std::max(o.diameter_a, o.diameter_b);
    const double side = o.width * d;
    const double mean_volume =
        std::numbers::pi / 6 *
        (o.x_a * std::pow(o.diameter_a, 3) + (1 - o.x_a) * std::pow(o.diameter_b, 3));
    const double height =
        std::max(4.0 * d_max, static_cast<double>(o.n) * mean_volume / (0.2 * side * side));
    const Vec3 lo = Vec3::Zero(), hi(side, side, 1.2 * height + 2 * d_max);
    std::mt19937_64 random(o.seed);
    insert::InsertionOptions placing;
    placing.period = Vec3(side, side, 0.0);
    const insert::BinaryMixture mixture(o.diameter_a, o.diameter_b, type_a, type_b, 1.0 - o.x_a,
                                        insert::BinaryMixture::Fraction::number);
    const auto spheres = insert::random_sequential(
        insert::BoxRegion(Vec3(0, 0, 0.1 * d_max), Vec3(side, side, height)), mixture, o.n, {},
        random, placing);
    ParticleStore store;
    store.reserve(spheres.size());
    for (const auto& s : spheres)
        store.add({.radius = s.radius,
                   .density = density,
                   .type = static_cast<std::uint32_t>(s.type),
                   .position = s.position});
    SimulationConfig c;
    c.gravity = Vec3(0, 0, -g);
    c.threads = o.threads;
    c.track_energy = false;
    const double fall_speed = std::sqrt(2.0 * g * height);
    c.time_step_check =
        TimeStepCheck::hertz_stiffness(store, k_n * std::sqrt(2.0) / o.softening, fall_speed);
    c.time_step = 0.45 * c.time_step_check.reference; // > 30 steps per floor impact
    BedSimulation sim(std::move(store), pair_table(o), c, Periodic<Axis::x, Axis::y>(lo, hi),
                      VerletList(0.1 * d), PlaneWall(lo, Vec3::UnitZ(), type_wall));

    const double fall = 2.0 * std::sqrt(2.0 * height / g), rest = 0.02;
    const auto total = static_cast<std::size_t>((fall + rest) / c.time_step);
    const auto falling = static_cast<std::size_t>(fall / c.time_step);
    const std::size_t samples = std::max<std::size_t>(o.samples, 1);
    PourResult r;
    PourObserver observer;
    ProgressLine line("pouring x_a = " + std::to_string(o.x_a), static_cast<double>(total),
                      o.progress);
    std::size_t next_sample = 1;
    for (std::size_t step = 1; step <= total; ++step) {
        observer.rate = step <= falling ? 5.0 : 300.0;
        if (step * samples >= next_sample * total) { // the sample-th of `samples` instants
            const observe::MixtureStatistics now = census_now(sim, observer);
            r.index_over_time.emplace_back(sim.time(), now.segregation_index);
            if (step == total)
                r.census = now;
            ++next_sample;
        } else {
            sim.step(observer);
        }
        line.update(static_cast<double>(step));
    }
    r.time = sim.time();
    r.steps = total;
    return r;
}

} // namespace asperity::examples::mixture
