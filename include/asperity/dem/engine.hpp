#pragma once
// Umbrella header of the particle-dynamics engine core: particles, boundaries, neighbour
// structures, contact history, integrators, walls and the Simulation composition
// (docs/engine-core.md).
#include "asperity/dem/boundary.hpp"
#include "asperity/dem/history.hpp"
#include "asperity/dem/integrate.hpp"
#include "asperity/dem/neighbour.hpp"
#include "asperity/dem/particles.hpp"
#include "asperity/dem/simulation.hpp"
#include "asperity/dem/wall.hpp"
