#pragma once
// The neighbour-structure role of a Simulation. A structure produces a HalfPairList containing
// at least every pair closer than its cut-off R_i + R_j + range + skin() (all structures list
// the pairs of a row in ascending index order, so the force loop sums the same contributions
// in the same order whichever structure found them). Pairs of two non-free particles (wall
// particles, fixed particles) are never listed.
//
// Protocol (Simulation::step): if needs_rebuild(...) the simulation detaches the contact
// history, may re-sort the particles, calls build(...), and re-attaches the history.
// Optional capabilities, each a concept the Simulation (or the checkpoint) asks for: the
// rebuild check over the particle parts of its threads, the check in two halves that can ride
// along with the drift, a build over threads, the memory it holds, its build positions.
#include "asperity/core/parallel.hpp"
#include "asperity/dem/boundary/periodic.hpp"
#include "asperity/dem/neighbour/half_pair_list.hpp"
#include "asperity/dem/neighbour/pair_cutoff.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <concepts>
#include <cstddef>
#include <vector>

namespace asperity::dem {

template <class N>
concept NeighbourStructure = std::default_initializable<N> &&
    requires(N& n, const N& cn, const ParticleStore& p, const Open& b, const PairCutoff& c) {
    /// Extra distance [m] beyond the cut-off kept in the list (0 when rebuilt every step). A
    /// structure with skin() > 0 needs a rebuild once a particle has moved more than skin() / 2
    /// since its build (the Simulation's analytic-wall candidates rely on that bound too).
    { cn.skin() } -> std::convertible_to<double>;
    /// True when the list no longer covers every interacting pair (or was never built).
    { cn.needs_rebuild(p, b) } -> std::same_as<bool>;
    n.build(p, b, c);
    { cn.pairs() } -> std::same_as<const HalfPairList&>;
    /// Number of builds so far.
    { cn.build_count() } -> std::convertible_to<std::size_t>;
};

/// A structure that splits its rebuild check over the Simulation's particle parts (one range
/// per thread, parallel::for_each_part); the answer must not depend on them.
template <class N, class Boundary = Open>
concept PartCheckingStructure = NeighbourStructure<N> &&
    requires(const N& cn, const ParticleStore& p, const Boundary& b, parallel::Parts parts) {
    { cn.needs_rebuild(p, b, parts) } -> std::same_as<bool>;
};

/// A structure whose rebuild check comes in two halves, so that a caller can check each
/// particle range where it has just moved it (the Simulation, in the drift): outdated(p),
/// whether the list was never built or the store's layout changed since, and
/// moved_beyond(p, b, begin, end), whether a particle in [begin, end) moved too far since the
/// build (valid only when not outdated). needs_rebuild is true exactly when either is.
template <class N, class Boundary = Open>
concept RangeCheckingStructure = NeighbourStructure<N> &&
    requires(const N& cn, const ParticleStore& p, const Boundary& b, std::size_t k) {
    { cn.outdated(p) } -> std::same_as<bool>;
    { cn.moved_beyond(p, b, k, k) } -> std::same_as<bool>;
};

/// A structure that can split its build over threads (with OpenMP); the list must be the same
/// for any thread count.
template <class N, class Boundary = Open>
concept ThreadBuildingStructure = NeighbourStructure<N> &&
    requires(N& n, const ParticleStore& p, const Boundary& b, const PairCutoff& c,
             std::size_t threads) {
    n.build(p, b, c, threads);
};

/// A structure that reports the memory it holds [bytes], its pair list included.
template <class N>
concept MemoryReportingStructure = NeighbourStructure<N> && requires(const N& cn) {
    { cn.bytes() } -> std::convertible_to<std::size_t>;
};

/// A structure that keeps the positions of its last build (one per particle, store order), so
/// that a checkpoint can rebuild the same list on restart.
template <class N>
concept BuildPositionsStructure = NeighbourStructure<N> && requires(const N& cn) {
    { cn.reference_positions() } -> std::convertible_to<const std::vector<Vec3>&>;
};

} // namespace asperity::dem
