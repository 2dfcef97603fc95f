// Engine-core benchmarks on a settled-like bed (benchmarks/dem/settled_packing.hpp): the
// issue-3 model (Hertz K_n = 3.44e9 + viscoelastic K_d = 380 + history spring k_t = 4.34e5,
// mu = 0.5), gravity, periodic in x and y, flat bottom wall, dt = 2e-7 s, skin 0.12 mm checked
// every step, for N = 3 400, 30 600 and 275 400 (the 30 600 bed tiled 3 x 3).
//   NeighbourBuild/N       VerletList::build (cell binning + CSR half list)
//   ForceLoop/N/threads    pair + wall forces at fixed positions (no history commit)
//   Step/N/threads         full steps; items/s = particle-steps per second
// threads > 1 only runs in parallel when built with OpenMP (cmake/AsperityOpenMP.cmake).
#include "settled_packing.hpp"

#include "asperity/dem/contact.hpp"
#include "asperity/dem/contact/damping/viscoelastic.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"

#include <benchmark/benchmark.h>

#include <map>

namespace {
using namespace asperity;
using namespace asperity::dem;

using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
using Box = Periodic<Axis::x, Axis::y>;
using BedSimulation =
    Simulation<Model, VerletList, VelocityVerlet<OrientationUpdate::none>, Box, PlaneWall>;

const bench::Bed& bed(std::size_t n) {
    static std::map<std::size_t, bench::Bed> beds;
    auto it = beds.find(n);
    if (it == beds.end()) {
        bench::Bed b =
            n == 275400 ? bench::replicate(bench::settled_bed(30600), 3) : bench::settled_bed(n);
        it = beds.emplace(n, std::move(b)).first;
    }
    return it->second;
}

ParticleStore store(const bench::Bed& b) {
    ParticleStore p;
    p.reserve(b.positions.size());
    for (const Vec3& x : b.positions)
        p.add({.radius = 0.5 * b.diameter, .density = 7900.0, .position = x});
    return p;
}

BedSimulation simulation(std::size_t n, std::size_t threads) {
    const bench::Bed& b = bed(n);
    Model::params m;
    m.normal = Hertz::from_stiffness(3.44e9);
    m.damping = Viscoelastic::from_coefficient(380.0);
    m.tangential = HistorySpring::from_stiffness(4.34e5, 0.5);
    SimulationConfig c;
    c.time_step = 2e-7;
    c.gravity = Vec3(0, 0, -9.81);
    c.time_step_check = TimeStepCheck::overridden();
    c.threads = threads;
    return {store(b),
            TypePairTable<Model::params>::uniform(m),
            c,
            Box(b.box_lo, b.box_hi),
            VerletList(0.12e-3),
            PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0)};
}

void NeighbourBuild(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    const bench::Bed& b = bed(n);
    ParticleStore p = store(b);
    p.reorder(layer_order(p, b.diameter, 2));
    const Box box(b.box_lo, b.box_hi);
    const PairCutoff cutoff = PairCutoff::contact_only(1, 0.5 * b.diameter);
    VerletList list(0.12e-3);
    for (auto _ : state) {
        list.build(p, box, cutoff);
        benchmark::DoNotOptimize(list.pairs().partners.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
    state.counters["pairs_per_particle"] = static_cast<double>(list.pairs().size()) / n;
}

void ForceLoop(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    BedSimulation sim = simulation(n, static_cast<std::size_t>(state.range(1)));
    for (auto _ : state) {
        sim.refresh_forces();
        benchmark::DoNotOptimize(sim.particles().forces().data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void Step(benchmark::State& state) {
    const auto n = static_cast<std::size_t>(state.range(0));
    BedSimulation sim = simulation(n, static_cast<std::size_t>(state.range(1)));
    sim.run(100); // warm-up: the list is built and sorted, contacts have formed
    for (auto _ : state)
        sim.step();
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
    state.counters["contacts_per_particle"] =
        2.0 * static_cast<double>(sim.pair_history().active_count()) / n;
    state.counters["bytes_per_particle"] = static_cast<double>(sim.bytes()) / n;
}

} // namespace

BENCHMARK(NeighbourBuild)->Arg(3400)->Arg(30600)->Arg(275400)->Unit(benchmark::kMillisecond);
BENCHMARK(ForceLoop)
    ->ArgsProduct({{3400, 30600, 275400}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(Step)
    ->ArgsProduct({{3400, 30600, 275400}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
