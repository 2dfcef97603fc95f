#pragma once
// Umbrella header of the observers: stress (Love-Weber), energy budget, solid fraction,
// contact census.
#include "asperity/dem/observe/contact_census.hpp"
#include "asperity/dem/observe/energy_budget.hpp"
#include "asperity/dem/observe/love_weber_stress.hpp"
#include "asperity/dem/observe/mixture_census.hpp"
#include "asperity/dem/observe/region_stress.hpp"
#include "asperity/dem/observe/solid_fraction.hpp"
#include "asperity/dem/observe/solution_theory.hpp"
#include "asperity/dem/observe/sphere_slab_volume.hpp"
