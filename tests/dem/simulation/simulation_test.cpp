#include "asperity/dem/simulation/simulation.hpp"

#include "../support/engine_fixtures.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <sstream>

using namespace asperity;
using namespace asperity::dem;
using test::SteelModel;

namespace {
using Box = Periodic<Axis::x, Axis::y>;
const Box box(Vec3(0, 0, 0), Vec3(8e-3, 8e-3, 0));

SimulationConfig config(double dt = 1e-7, std::size_t threads = 1) {
    SimulationConfig c;
    c.time_step = dt;
    c.gravity = Vec3(0, 0, -9.81);
    c.time_step_check = TimeStepCheck::overridden();
    c.threads = threads;
    c.sort_interval = 0;
    return c;
}

// A polydisperse (radii 0.2 .. 0.6 mm) granular gas at solid fraction ~0.2 falling on a plane,
// periodic in x and y; dt = 5e-8 s resolves the smallest pairs' collisions in ~17 steps.
ParticleStore gas(std::uint64_t seed = 1) {
    return test::random_spheres(250, 0.2e-3, 0.6e-3, Vec3(0, 0, 0), Vec3(8e-3, 8e-3, 3e-3), box,
                                0.0, 1.0, seed);
}

template <class N>
using GasSimulation = Simulation<SteelModel, N, VelocityVerlet<>, Box, PlaneWall>;

template <class N>
GasSimulation<N> make_gas(N neighbours, std::size_t threads = 1) {
    return {gas(),
            TypePairTable<SteelModel::params>::uniform(test::steel_params()),
            config(5e-8, threads),
            box,
            std::move(neighbours),
            PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0)};
}
} // namespace

TEST_CASE("all neighbour structures give bit-identical forces to all-pairs") {
    auto reference = make_gas(AllPairs{});
    auto cells = make_gas(CellList{});
    auto verlet = make_gas(VerletList(0.05e-3));
    std::size_t contacts = 0;
    for (int s = 0; s < 3000; ++s) {
        reference.step();
        cells.step();
        verlet.step();
        contacts += reference.pair_history().active_count();
    }
    // Same pairs in the same row order: the sums are identical, not just close.
    const auto& p = reference.particles();
    int differing = 0;
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i) {
        differing += p.force(i) != cells.particles().force(i);
        differing += p.force(i) != verlet.particles().force(i);
        differing += p.torque(i) != verlet.particles().torque(i);
        differing += p.position(i) != verlet.particles().position(i);
    }
    CHECK(differing == 0);
    CHECK(contacts > 1000);                               // collisions happened
    CHECK(verlet.neighbours().build_count() < 3000 / 10); // the Verlet list was reused
    CHECK(verlet.neighbours().build_count() > 1);         // and rebuilt as particles moved
}

TEST_CASE("a wall moving into resting particles: a Verlet run finds every contact a scan finds") {
    // The gas at rest (it falls 0.2 um in the run) and a lid coming down at 2 m/s: the lid moves
    // 8 skins, at least 3 of them before it reaches the first sphere, while no particle moves
    // enough to rebuild the Verlet list, so only the remade lists of particles near each wall
    // can give it its contacts (a run that never remade them: 1 306 differences).
    using Scanned = Simulation<SteelModel, CellList, VelocityVerlet<>, Box, PlaneWall, PlaneWall>;
    using Listed = Simulation<SteelModel, VerletList, VelocityVerlet<>, Box, PlaneWall, PlaneWall>;
    const auto floor = PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0);
    const auto lid = PlaneWall(Vec3(0, 0, 3.15e-3), -Vec3::UnitZ(), 0, Vec3(0, 0, -2.0));
    const auto table = TypePairTable<SteelModel::params>::uniform(test::steel_params());
    const ParticleStore resting = test::random_spheres(250, 0.2e-3, 0.6e-3, Vec3(0, 0, 0),
                                                       Vec3(8e-3, 8e-3, 3e-3), box, 0.0, 0.0, 1);
    Scanned scan(resting, table, config(5e-8), box, CellList{}, floor, lid);
    Listed listed(resting, table, config(5e-8), box, VerletList(0.05e-3), floor, lid);
    int lid_touching = 0, differing = 0;
    for (int s = 0; s < 4000; ++s) {
        scan.step();
        listed.step();
        lid_touching += scan.wall_load(1).force.z() > 0.0;
        differing += scan.wall_load(1).force != listed.wall_load(1).force;
    }
    for (ParticleStore::Index i = 0; i < scan.particles().owned_count(); ++i)
        differing += scan.particles().position(i) != listed.particles().position(i);
    CHECK(differing == 0);
    CHECK(lid_touching > 1000); // the lid pressed on particles from step ~2800 (1 241 steps)
    CHECK(listed.neighbours().build_count() < 4000 / 10);
}

namespace {
// Hertz without its lane overload: a model of it is not lane-parallel, so the engine evaluates
// its pairs one at a time.
struct ScalarHertz : Hertz {
    static NormalResult evaluate(const params& p, const ContactGeometry& g, state& s) noexcept {
        return Hertz::evaluate(p, g, s);
    }
};
using ScalarSteel = Contact<ScalarHertz, Viscoelastic, HistorySpring>;
static_assert(SteelModel::lane_parallel && !ScalarSteel::lane_parallel);

// The gas with its particles alternately of type 0 and 1 (the same parameters for all pairs).
ParticleStore two_types(const ParticleStore& g) {
    ParticleStore p;
    for (ParticleStore::Index i = 0; i < g.owned_count(); ++i)
        p.add({.radius = g.radius(i),
               .density = 7900.0,
               .type = static_cast<std::uint32_t>(i % 2),
               .position = g.position(i),
               .velocity = g.velocity(i)});
    return p;
}

template <class Model>
Simulation<Model, VerletList, VelocityVerlet<>, Box, PlaneWall> gas_of(ParticleStore p,
                                                                       std::size_t types) {
    TypePairTable<typename Model::params> table(types);
    for (std::size_t a = 0; a < types; ++a)
        for (std::size_t b = a; b < types; ++b) {
            typename Model::params q;
            const auto steel = test::steel_params();
            q.normal = steel.normal;
            q.damping = steel.damping;
            q.tangential = steel.tangential;
            table.set(a, b, q);
        }
    return {std::move(p), std::move(table),    config(5e-8),
            box,          VerletList(0.05e-3), PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0)};
}
} // namespace

TEST_CASE("lane groups of contacts step exactly as contacts one at a time") {
    // A lane-parallel model (core/lanes.hpp) against the same laws evaluated one pair at a time:
    // the same trajectory bit for bit without fused multiply-adds, to round-off with them.
    // Two types exercise groups of mixed type pairs, which fall back to one pair at a time.
    for (const std::size_t types : {1, 2}) {
        const ParticleStore start = types == 1 ? gas() : two_types(gas());
        auto lane_run = gas_of<SteelModel>(start, types);
        auto scalar_run = gas_of<ScalarSteel>(start, types);
        std::size_t contacts = 0;
        for (int s = 0; s < 2000; ++s) {
            lane_run.step();
            scalar_run.step();
            contacts += lane_run.pair_history().active_count();
        }
        CHECK(contacts > 1000);
        double worst = 0.0;
        for (ParticleStore::Index i = 0; i < start.owned_count(); ++i) {
            worst = std::max(
                worst,
                (lane_run.particles().position(i) - scalar_run.particles().position(i)).norm());
            worst = std::max(worst, (lane_run.particles().angular_velocity(i) -
                                     scalar_run.particles().angular_velocity(i))
                                            .norm() *
                                        1e-9);
        }
#ifdef __FMA__
        CHECK(worst < 1e-15);
#else
        CHECK(worst == 0.0);
#endif
    }
}

TEST_CASE("a fixed thread count is bit-for-bit reproducible; counts differ by round-off") {
    auto a = make_gas(VerletList(0.05e-3), 3);
    auto b = make_gas(VerletList(0.05e-3), 3);
    auto one = make_gas(VerletList(0.05e-3), 1);
    for (int s = 0; s < 500; ++s) {
        a.step();
        b.step();
        one.step();
    }
    double worst = 0.0;
    for (ParticleStore::Index i = 0; i < a.particles().owned_count(); ++i) {
        CHECK(a.particles().position(i) == b.particles().position(i));
        worst = std::max(worst, (a.particles().position(i) - one.particles().position(i)).norm());
    }
    // Different block sums differ in the last bits only (500 steps of a dilute gas).
    CHECK(worst < 1e-15);
}

namespace {
// Nine spheres at rest, then A moving at 1 m/s towards B, 0.2 mm apart (not listed with a skin
// of 0.05 mm): with 3 threads A and B are rows 9 and 10, in the last part, so only that part's
// displacement check can call for the rebuild that lists them. Returns A's final velocity.
template <class Integ>
double bounce_in_last_part() {
    ParticleStore p;
    for (int k = 0; k < 9; ++k)
        p.add({.radius = 0.6e-3, .density = 7900.0, .position = Vec3(0, 2e-3 * k, 0)});
    p.add({.radius = 0.6e-3,
           .density = 7900.0,
           .position = Vec3(5e-3, 0, 0),
           .velocity = Vec3(1, 0, 0)});
    p.add({.radius = 0.6e-3, .density = 7900.0, .position = Vec3(6.4e-3, 0, 0)});
    SimulationConfig c = config(1e-7, 3);
    c.gravity = Vec3::Zero();
    Simulation<SteelModel, VerletList, Integ, Open> sim(
        p, TypePairTable<SteelModel::params>::uniform(test::steel_params()), c, Open{},
        VerletList(0.05e-3));
    sim.run(3000); // contact after ~2 000 steps, for ~50
    CHECK(sim.neighbours().build_count() > 1);
    return sim.particles().velocity(9).x();
}
} // namespace

TEST_CASE("the displacement check in the drift: a rebuild due in the last part is not missed") {
    // Without that rebuild A would pass through B at 1 m/s; with it, it hands B most of its
    // momentum (equal masses: A keeps (1 - e) / 2 = 0.06 m/s for this model's e = 0.88).
    CHECK(bounce_in_last_part<VelocityVerlet<>>() < 0.1);
    CHECK(bounce_in_last_part<PositionVerlet<>>() < 0.1);
}

TEST_CASE("simulations stepped on the threads of a user's parallel region run as alone") {
    // One simulation per thread of the user's (a parameter sweep): the engine's per-part passes
    // must not take the user's threads for its own and skip parts (rebuilds, the first step).
    auto alone = make_gas(VerletList(0.05e-3), 2);
    auto first = make_gas(VerletList(0.05e-3), 2);
    auto second = make_gas(VerletList(0.05e-3), 2);
    for (int s = 0; s < 1500; ++s)
        alone.step();
    GasSimulation<VerletList>* sims[] = {&first, &second};
    ASPERITY_OMP_PARALLEL_FOR(2)
    for (int k = 0; k < 2; ++k)
        for (int s = 0; s < 1500; ++s)
            sims[k]->step();
    REQUIRE(alone.neighbours().build_count() > 1);
    int differing = 0;
    for (ParticleStore::Index i = 0; i < alone.particles().owned_count(); ++i)
        for (const auto* sim : sims)
            differing += sim->particles().position(i) != alone.particles().position(i);
    CHECK(differing == 0);
}

TEST_CASE("more threads than rows: the empty force blocks add nothing") {
    // Two spheres meeting head-on above the plane: with 4 threads, blocks 2 and 3 hold no rows
    // and begin at the end of the store (they must not read past it).
    ParticleStore p;
    p.add({.radius = 0.6e-3,
           .density = 7900.0,
           .position = Vec3(3e-3, 4e-3, 2e-3),
           .velocity = Vec3(0.5, 0, 0)});
    p.add({.radius = 0.6e-3,
           .density = 7900.0,
           .position = Vec3(4.3e-3, 4e-3, 2e-3),
           .velocity = Vec3(-0.5, 0, 0)});
    const auto make = [&](std::size_t threads) {
        return GasSimulation<VerletList>(
            p, TypePairTable<SteelModel::params>::uniform(test::steel_params()),
            config(5e-8, threads), box, VerletList(0.05e-3),
            PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0));
    };
    auto four = make(4), one = make(1);
    for (int s = 0; s < 4000; ++s) {
        four.step();
        one.step();
    }
    REQUIRE(one.particles().velocity(0).x() < 0.0); // they collided and bounced back
    for (ParticleStore::Index i = 0; i < 2; ++i)
        CHECK((four.particles().position(i) - one.particles().position(i)).norm() < 1e-15);
}

TEST_CASE("contact history survives neighbour rebuilds and re-sorting") {
    // Sliding spheres under friction: the history spring carries the tangential force, so a
    // lost history would change the trajectory by far more than round-off. With 4 particles
    // per layer the re-sort also cuts the layers into bands (layer_strips).
    for (const std::size_t layer_particles : {std::size_t{2048}, std::size_t{4}}) {
        CAPTURE(layer_particles);
        auto sorted = [&] {
            SimulationConfig c = config(5e-8);
            c.sort_interval = 1; // re-sort at every rebuild
            c.layer_particles = layer_particles;
            return GasSimulation<VerletList>(
                gas(), TypePairTable<SteelModel::params>::uniform(test::steel_params()), c, box,
                VerletList(0.02e-3), PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0));
        }();
        auto reference = make_gas(AllPairs{});
        double spring = 0.0;
        for (int s = 0; s < 3000; ++s) {
            sorted.step();
            reference.step();
            reference.pair_history().for_each_active(
                reference.neighbours().pairs(), reference.particles(),
                [&](auto, auto, const auto& st) {
                    spring = std::max(spring, std::abs(st.tangential.displacement[0]));
                });
        }
        CHECK(sorted.neighbours().build_count() > 5);
        CHECK(spring > 0.0);
        double worst = 0.0;
        for (ParticleStore::Index i = 0; i < reference.particles().owned_count(); ++i) {
            const auto id = reference.particles().id(i);
            const auto j = *sorted.particles().index_of(id);
            worst = std::max(
                worst, (reference.particles().velocity(i) - sorted.particles().velocity(j)).norm());
        }
        CHECK(worst < 1e-12); // m/s: summation order differs after re-sorting, nothing else
    }
}

TEST_CASE("bad input is refused with a clear error") {
    const auto table = TypePairTable<SteelModel::params>::uniform(test::steel_params());
    using Sim = Simulation<SteelModel, AllPairs, VelocityVerlet<>, Open>;
    ParticleStore two;
    two.add({.radius = 0.6e-3, .density = 7900.0, .position = Vec3(0, 0, 0)});
    two.add({.radius = 0.6e-3, .density = 7900.0, .position = Vec3(1.3e-3, 0, 0)});

    SUBCASE("time step above the reference") {
        SimulationConfig c = config(5e-7);
        c.time_step_check = TimeStepCheck::hertz_stiffness(two, 3.44e9, 1.0);
        CHECK_THROWS_WITH_AS(Sim(two, table, c), doctest::Contains("'time_step' = 4.9999"),
                             InvalidParameter);
        c.time_step_check.reject_fraction = 3.0;
        std::ostringstream warnings;
        c.warnings = &warnings;
        Sim accepted(two, table, c);
        CHECK(warnings.str().find("warning: time step") != std::string::npos);
    }
    SUBCASE("no time-step reference") {
        SimulationConfig c = config();
        c.time_step_check = TimeStepCheck{};
        CHECK_THROWS_WITH_AS(Sim(two, table, c), doctest::Contains("time_step_check.reference"),
                             InvalidParameter);
    }
    SUBCASE("overlapping start beyond the bound") {
        ParticleStore p = two;
        p.position(1).x() = 0.8e-3; // alpha = 0.4 mm = 0.67 R
        CHECK_THROWS_WITH_AS(Sim(p, table, config()),
                             doctest::Contains("particle id 0 and particle id 1"),
                             InvalidParameter);
    }
    SUBCASE("wall group without particles") {
        using WallSim =
            Simulation<SteelModel, AllPairs, VelocityVerlet<>, Open, WallGroup<WallGroupRotation>>;
        CHECK_THROWS_WITH_AS(WallSim(two, table, config(), Open{}, AllPairs{},
                                     WallGroup<WallGroupRotation>(
                                         0, WallGroupRotation(Vec3::Zero(), Vec3::UnitZ(), 1.0))),
                             doctest::Contains("particle count of wall group 0"), InvalidParameter);
    }
    SUBCASE("periodic box shorter than twice the cut-off") {
        using PSim = Simulation<SteelModel, VerletList, VelocityVerlet<>, Box>;
        const Box tiny(Vec3(0, 0, 0), Vec3(2e-3, 8e-3, 0));
        CHECK_THROWS_WITH_AS(PSim(two, table, config(), tiny, VerletList(0.1e-3)),
                             doctest::Contains("periodic box length x"), InvalidParameter);
    }
    SUBCASE("type without parameters, zero threads, zero layer particles, empty store") {
        ParticleStore p = two;
        p.add({.radius = 0.6e-3, .density = 7900.0, .type = 1, .position = Vec3(0, 5e-3, 0)});
        CHECK_THROWS_AS(Sim(p, table, config()), InvalidParameter);
        CHECK_THROWS_AS(Sim(two, table, config(1e-7, 0)), InvalidParameter);
        SimulationConfig c = config();
        c.layer_particles = 0;
        CHECK_THROWS_WITH_AS(Sim(two, table, c), doctest::Contains("'layer_particles'"),
                             InvalidParameter);
        CHECK_THROWS_AS(Sim(ParticleStore{}, table, config()), InvalidParameter);
    }
}

TEST_CASE("the instability guard names the particles, the step and the time") {
    const auto table = TypePairTable<SteelModel::params>::uniform(test::steel_params());
    ParticleStore p;
    p.add({.radius = 0.6e-3,
           .density = 7900.0,
           .position = Vec3(0, 0, 0),
           .velocity = Vec3(300, 0, 0)});
    p.add({.radius = 0.6e-3, .density = 7900.0, .position = Vec3(1.25e-3, 0, 0)});
    SimulationConfig c = config(1e-6); // far too coarse for a 300 m/s impact: alpha = 0.42 R
    Simulation<SteelModel, AllPairs, VelocityVerlet<>, Open> sim(p, table, c);
    CHECK_THROWS_WITH_AS(sim.run(10),
                         doctest::Contains("unstable at step 0, t = 0 s: overlap / radius of "
                                           "particle id 0 and particle id 1"),
                         SimulationUnstable);

    Simulation<SteelModel, AllPairs, VelocityVerlet<>, Open> nan(p, table, config());
    nan.particles().velocity(1).y() = std::nan("");
    CHECK_THROWS_WITH_AS(nan.step(),
                         doctest::Contains("non-finite position or velocity of particle id 1"),
                         SimulationUnstable);
    // The guard's sums run inside the integrator's last pass, part by part: the same with two
    // threads (particle 1 in the second part) and with the other integrator.
    Simulation<SteelModel, AllPairs, PositionVerlet<>, Open> nan_threads(p, table, config(1e-7, 2));
    nan_threads.particles().velocity(1).y() = std::nan("");
    CHECK_THROWS_WITH_AS(nan_threads.step(),
                         doctest::Contains("non-finite position or velocity of particle id 1"),
                         SimulationUnstable);
}

TEST_CASE("a sphere at rest on a plane or on a plate of wall particles loads it with its weight") {
    const auto table = TypePairTable<SteelModel::params>::uniform(test::steel_params());
    const double r = 0.6e-3;
    ParticleStore p;
    const double mass = 4.0 / 3.0 * std::numbers::pi * r * r * r * 7900.0;
    const double weight = mass * 9.81;
    // Start at the Hertz equilibrium overlap (same K_n against the plane and a wall particle):
    // an elastic bounce at mm/s would take seconds to damp (e -> 1 at low speed).
    const double rest = std::pow(weight / 3.44e9, 2.0 / 3.0);
    p.add({.radius = r, .density = 7900.0, .position = Vec3(0, 0, r - rest)});
    // A plate of 3 x 3 wall particles to the side and below the plane (which ignores what is
    // behind it), with a second ball on its middle particle.
    for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
            p.add({.radius = r,
                   .density = 7900.0,
                   .position = Vec3(5e-3 + a * 2 * r, b * 2 * r, -6 * r),
                   .motion = Motion::prescribed,
                   .group = 0});
    p.add({.radius = r, .density = 7900.0, .position = Vec3(5e-3, 0, -4 * r - rest)});
    Simulation<SteelModel, VerletList, VelocityVerlet<>, Open, PlaneWall,
               WallGroup<WallGroupTranslation>>
        sim(p, table, config(2e-7), Open{}, VerletList(0.1e-3),
            PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0),
            WallGroup<WallGroupTranslation>(0, WallGroupTranslation{}));
    sim.run(5000); // 1 ms: the small start transient (rest is approximate) has died out
    CHECK(sim.wall_load(0).force.z() == doctest::Approx(-weight).epsilon(1e-6));
    CHECK(std::abs(sim.wall_load(0).force.x()) < 1e-9 * weight);
    CHECK(sim.wall_load(1).force.z() == doctest::Approx(-weight).epsilon(1e-6));
    // The plate's torque about its centre vanishes for a ball on its middle particle.
    CHECK(sim.wall_load(1).torque.norm() < 1e-6 * weight * r);
    CHECK(sim.step_energy().elastic > 0.0);
}

TEST_CASE("a sliding sphere ends rolling without slip at 5/7 of its speed (v = omega R)") {
    // Solid sphere, Coulomb friction mu on a plane: friction decelerates the centre and spins
    // the sphere up until v = omega R; then v = 5/7 v0 (angular momentum about the contact
    // point is conserved), reached at t = 2 v0 / (7 mu g).
    using Model = test::SteelModel;
    const auto table = TypePairTable<Model::params>::uniform(test::steel_params(0.5));
    const double r = 0.6e-3, v0 = 0.05, g = 9.81;
    ParticleStore p;
    const double mass = 4.0 / 3.0 * std::numbers::pi * r * r * r * 7900.0;
    const double rest = std::pow(mass * g / 3.44e9, 2.0 / 3.0); // Hertz equilibrium overlap
    p.add({.radius = r,
           .density = 7900.0,
           .position = Vec3(0, 0, r - rest),
           .velocity = Vec3(v0, 0, 0)});
    Simulation<Model, AllPairs, VelocityVerlet<>, Open, PlaneWall> sim(
        p, table, config(2e-7), Open{}, AllPairs{}, PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0));
    const double t_roll = 2.0 * v0 / (7.0 * 0.5 * g);
    sim.run(static_cast<std::size_t>(1.5 * t_roll / 2e-7));
    const double v = sim.particles().velocity(0).x();
    const double spin = sim.particles().angular_velocity(0).y(); // rolling in +x spins about +y
    // The undamped tangential spring keeps a residual oscillation of ~4e-5 m/s after sticking
    // (|s| = mu m g / k_t at the Coulomb limit times its angular frequency), 1e-3 of v.
    CHECK(v == doctest::Approx(5.0 / 7.0 * v0).epsilon(2e-3));
    CHECK(spin * (r - rest) == doctest::Approx(v).epsilon(2e-3));
}

TEST_CASE("observers see every contact and may add body forces") {
    struct Observer {
        std::size_t contacts = 0;
        std::size_t wall_contacts = 0;
        void on_contact(const ContactRecord<SteelModel::result>& c) {
            ++contacts;
            wall_contacts += c.wall >= 0;
            CHECK(c.geometry.overlap > 0.0);
        }
        void add_forces(ParticleStore& p, double) {
            for (ParticleStore::Index i = 0; i < p.owned_count(); ++i)
                p.force(i).z() += p.mass(i) * 9.81; // cancels gravity
        }
    };
    auto sim = make_gas(VerletList(0.05e-3));
    Observer observer;
    for (int s = 0; s < 2000; ++s)
        sim.step(observer);
    CHECK(observer.contacts > 100);
    CHECK(observer.wall_contacts < observer.contacts);
    // No gravity left: momentum along z only changes through the wall.
    auto free_fall = make_gas(VerletList(0.05e-3));
    free_fall.run(2000);
    double pz_observed = 0.0, pz_falling = 0.0;
    for (ParticleStore::Index i = 0; i < sim.particles().owned_count(); ++i) {
        pz_observed += sim.particles().mass(i) * sim.particles().velocity(i).z();
        pz_falling += free_fall.particles().mass(i) * free_fall.particles().velocity(i).z();
    }
    CHECK(pz_observed > pz_falling);
}

TEST_CASE("restored history continues a run bit-for-bit (checkpoint protocol)") {
    auto original = make_gas(VerletList(0.05e-3));
    original.run(1500);
    // Save what a checkpoint saves: particles (with forces), clock, histories.
    std::vector<ContactHistory<SteelModel::state>::KeyedEntry> pairs;
    original.pair_history().for_each_active(original.neighbours().pairs(), original.particles(),
                                            [&](auto id_i, auto id_j, const auto& s) {
                                                pairs.push_back({id_i, id_j, s});
                                            });
    std::vector<std::pair<WallContactKey, SteelModel::state>> walls;
    original.wall_history().for_each([&](const auto& k, const auto& s) {
        walls.push_back({k, s});
    });
    REQUIRE(!pairs.empty());
    ParticleStore saved = original.particles();
    GasSimulation<VerletList> restored(
        saved, TypePairTable<SteelModel::params>::uniform(test::steel_params()), config(5e-8), box,
        VerletList(0.05e-3), PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0));
    for (ParticleStore::Index i = 0; i < saved.owned_count(); ++i) { // the saved forces
        restored.particles().force(i) = saved.force(i);
        restored.particles().torque(i) = saved.torque(i);
    }
    CHECK(restored.restore_history(pairs, walls) == pairs.size());
    restored.set_clock(original.time(), original.step_count());
    original.run(500);
    restored.run(500);
    int differing = 0;
    for (ParticleStore::Index i = 0; i < saved.owned_count(); ++i)
        differing += original.particles().position(i) != restored.particles().position(i);
    CHECK(differing == 0);
}
