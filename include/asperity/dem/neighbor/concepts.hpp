#pragma once
// The neighbour-structure role of a Simulation. A structure produces a HalfPairList containing
// at least every pair closer than its cut-off R_i + R_j + range + skin() (all structures list
// the pairs of a row in ascending index order, so the force loop sums the same contributions
// in the same order whichever structure found them). Pairs of two non-free particles (wall
// particles, fixed particles) are never listed.
//
// Protocol (Simulation::step): if needs_rebuild(...) the simulation detaches the contact
// history, may re-sort the particles, calls build(...), and re-attaches the history.
#include "asperity/dem/boundary/periodic.hpp"
#include "asperity/dem/neighbor/half_pair_list.hpp"
#include "asperity/dem/neighbor/pair_cutoff.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <concepts>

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

} // namespace asperity::dem
