// The engine's optional capabilities as concepts: the shipped integrators, neighbour structures
// and observers have the ones the Simulation asks for, and types without them do not.
#include "asperity/dem/engine.hpp"

#include <doctest/doctest.h>

using namespace asperity;
using namespace asperity::dem;

namespace {
using Box = Periodic<Axis::x, Axis::y>;

// An integrator of the role alone: the Simulation runs its passes on one thread.
struct PlainIntegrator {
    static constexpr double force_time_fraction = 1.0;
    void advance_positions(ParticleStore&, double) const noexcept {}
    void advance_velocities(ParticleStore&, double) const noexcept {}
};
// Takes the parts but no per-part hook.
struct PartsOnly : PlainIntegrator {
    using PlainIntegrator::advance_positions;
    using PlainIntegrator::advance_velocities;
    void advance_positions(ParticleStore&, double, parallel::Parts) const noexcept {}
    void advance_velocities(ParticleStore&, double, parallel::Parts) const noexcept {}
};

struct RecordsContacts {
    template <class Result>
    void on_contact(const ContactRecord<Result>&) {}
};
struct AddsDrag {
    void add_forces(ParticleStore&, double) {}
};
} // namespace

// Integrators (dem/integrate/concepts.hpp).
static_assert(PartHookIntegrator<VelocityVerlet<>>);
static_assert(PartHookIntegrator<VelocityVerlet<OrientationUpdate::none>>);
static_assert(PartHookIntegrator<PositionVerlet<>>);
static_assert(PartHookIntegrator<PositionVerlet<OrientationUpdate::none>>);
static_assert(Integrator<PlainIntegrator> && !PartAwareIntegrator<PlainIntegrator>);
static_assert(PartAwareIntegrator<PartsOnly> && !PartHookIntegrator<PartsOnly>);

// Neighbour structures (dem/neighbour/concepts.hpp), with the open and a periodic boundary.
static_assert(RangeCheckingStructure<VerletList> && RangeCheckingStructure<VerletList, Box>);
static_assert(PartCheckingStructure<VerletList> && PartCheckingStructure<VerletList, Box>);
static_assert(ThreadBuildingStructure<VerletList> && ThreadBuildingStructure<VerletList, Box>);
static_assert(ThreadBuildingStructure<CellList> && ThreadBuildingStructure<CellList, Box>);
static_assert(MemoryReportingStructure<VerletList> && MemoryReportingStructure<CellList>);
static_assert(BuildPositionsStructure<VerletList>);
static_assert(!RangeCheckingStructure<CellList> && !PartCheckingStructure<CellList>);
static_assert(!BuildPositionsStructure<CellList>);
static_assert(!RangeCheckingStructure<AllPairs> && !PartCheckingStructure<AllPairs>);
static_assert(!ThreadBuildingStructure<AllPairs> && !MemoryReportingStructure<AllPairs>);

// Observers (dem/simulation/concepts.hpp).
static_assert(ContactObserver<RecordsContacts, double> && !ForceAddingObserver<RecordsContacts>);
static_assert(ForceAddingObserver<AddsDrag> && !ContactObserver<AddsDrag, double>);
static_assert(!ContactObserver<NoObserver, double> && !ForceAddingObserver<NoObserver>);

TEST_CASE("engine capabilities are checked at compile time") {
    CHECK(PartHookIntegrator<VelocityVerlet<>>);
    CHECK(ThreadBuildingStructure<VerletList, Box>);
}
