#pragma once
// Umbrella header of the neighbour structures.
#include "asperity/dem/neighbour/all_pairs.hpp"
#include "asperity/dem/neighbour/cell_list.hpp"
#include "asperity/dem/neighbour/concepts.hpp"
#include "asperity/dem/neighbour/half_pair_list.hpp"
#include "asperity/dem/neighbour/pair_cutoff.hpp"
#include "asperity/dem/neighbour/verlet_list.hpp"
