#pragma once
// What an observer's on_contact receives for each interacting contact during a step.
#include "asperity/dem/contact/geometry.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <cstdint>

namespace asperity::dem {

template <class Result>
struct ContactRecord {
    ParticleStore::Id id_i; ///< particle i (of a pair: the one of smaller index, any id)
    ParticleStore::Id id_j; ///< particle j, or ParticleStore::invalid_id for an analytic wall
    std::int32_t wall;      ///< position of the analytic wall in the wall pack, -1 for a pair
    const ContactGeometry& geometry; ///< overlap, normal (j to i), velocities, arms
    const Result& result; ///< forces on i (j gets -force_i), torques, energies, new state
};

} // namespace asperity::dem
