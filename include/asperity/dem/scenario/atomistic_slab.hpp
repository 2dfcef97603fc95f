#pragma once
// Atomistic adhesion between two gold slabs (seed ch. 1 §IV.C, Figures 1.5-1.8): the London
// attraction (1.28) summed over every atom pair (london_slab_sum.hpp) of two FCC slabs
// (fcc_slab.hpp), as a function of the number of layers (Figure 1.6) and of a sinusoidal
// roughness (Figure 1.8), its continuum limit, and the effective Hamaker constant that carries
// the rough result to the DEM van der Waals laws (dem/contact/adhesion/).
//
// Inputs: r = 1.4 Å (the seed), so a = 2 sqrt(2) r = 3.96 Å (touching spheres along <110>;
// gold's measured a is 4.08 Å) and rho = 4/a^3 = 0.0644 Å^-3; the centre-to-centre gap 4 Å and
// the 400 Å side of the seed. The seed gives no Hamaker constant; A = 4.0e-19 J is the upper end
// of Israelachvili's range for metals (Au, Ag, Cu: 2.5-4.0e-19 J; Intermolecular and Surface
// Forces, ch. 13, table of Hamaker constants), so C = A/(pi^2 rho^2). The layer and roughness
// fractions do not depend on A; forces scale with it.
//
// Continuum gap: each atomic layer stands for a slice of thickness a/2 centred on it, so the
// continuum surfaces lie a/4 outside the outer layers and the continuum gap is
// D = gap - a/2 (2.02 Å at the 4 Å gap); the layer sum is then the midpoint rule of the
// continuum's double integral over depth and converges to A/(6 pi D^3) as (a/2)/D -> 0, with
// the relative deficit (a/2)^2/D^2 to leading order (the midpoint rule underestimates the
// integral of the convex 1/z^5). At the 4 Å gap, where (a/2)/D ~ 1, the expansion fails and
// the sum is 0.57 of A/(6 pi D^3): the continuum needs a larger D (matching_gap, 2.44 Å) to
// agree.
//
// Roughness (Figure 1.8): by default one slab is rough and the other smooth (Figure 1.7 shows
// one rough gold surface); with RoughFaces::both the peaks of two rough slabs face each other.
#include "asperity/core/error.hpp"
#include "asperity/dem/scenario/fcc_slab.hpp"
#include "asperity/dem/scenario/london_slab_sum.hpp"

#include <cmath>
#include <vector>

namespace asperity::dem::scenario {

/// Which faces carry the roughness of Figure 1.8.
enum class RoughFaces {
    both, ///< both slabs rough, peaks facing peaks (the closest approach stays the gap)
    one   ///< the lower slab rough, the upper one smooth
};

/// The two slabs and the pair law; lengths in Å, A in J. Validated by make().
struct AtomisticSlabSetup {
    double atom_radius_angstrom = 1.4;        ///< r [Å] (seed §IV.C)
    double side_angstrom = 400.0;             ///< lateral side of each slab [Å] (Figure 1.6)
    double gap_angstrom = 4.0;                ///< centre-to-centre gap across the faces [Å]
    double hamaker_constant = 4.0e-19;        ///< A [J] (Israelachvili ch. 13, metals)
    double cutoff_angstrom = 20.0;            ///< r_c [Å] of the rough sums
    double roughness_period_diameters = 20.0; ///< lambda / (2r) (Figure 1.8)
    RoughFaces rough_faces = RoughFaces::one; ///< Figure 1.7 shows one rough surface

    /// Throws InvalidParameter for r, side (< 2r), gap, A, period or r_c not > 0.
    [[nodiscard]] static AtomisticSlabSetup make(AtomisticSlabSetup s) {
        check::positive("atom_radius_angstrom", s.atom_radius_angstrom, "Å");
        check::at_least("side_angstrom", s.side_angstrom, 2.0 * s.atom_radius_angstrom,
                        "one atomic diameter");
        check::positive("gap_angstrom", s.gap_angstrom, "Å");
        check::positive("hamaker_constant", s.hamaker_constant, "J");
        check::positive("roughness_period_diameters", s.roughness_period_diameters);
        check::positive("cutoff_angstrom", s.cutoff_angstrom, "Å");
        return s;
    }
    [[nodiscard]] FccLattice lattice() const noexcept { return {atom_radius_angstrom}; }
    /// C = A / (pi^2 rho^2) [J Å^6].
    [[nodiscard]] double london_c() const {
        return london_coefficient(hamaker_constant, lattice().number_density());
    }
    /// The continuum gap D = gap - a/2 [Å] (header comment).
    [[nodiscard]] double continuum_gap() const noexcept {
        return gap_angstrom - lattice().layer_spacing();
    }
    /// A slab of `layers` layers with peak-to-valley roughness depth_angstrom [Å].
    [[nodiscard]] FccSlab slab(int layers, double depth_angstrom = 0.0) const {
        return FccSlab::make(
            atom_radius_angstrom, side_angstrom, layers,
            {depth_angstrom, roughness_period_diameters * 2.0 * atom_radius_angstrom});
    }
};

/// Figure 1.6: force against the number of layers of each smooth slab.
struct LayerStudy {
    std::vector<double> force;        ///< [N] for 1, 2, ... layers each (exact sums)
    double first_pair_fraction = 0.0; ///< face-layer pair / force.back()
    double ten_layer_fraction = 0.0;  ///< 10 layers each / force.back()
};

/// The exact smooth sums for 1 .. max_layers (>= 10) layers.
[[nodiscard]] inline LayerStudy layer_study(const AtomisticSlabSetup& setup, int max_layers) {
    check::in_range("max_layers", max_layers, 10, 100000);
    const auto pair_forces =
        smooth_layer_pair_forces(setup.slab(max_layers), setup.gap_angstrom, setup.london_c());
    LayerStudy study;
    for (int n = 1; n <= max_layers; ++n)
        study.force.push_back(smooth_force_of_layers(pair_forces, n));
    study.first_pair_fraction = pair_forces.front() / study.force.back();
    study.ten_layer_fraction = study.force[9] / study.force.back();
    return study;
}

/// One point of Figure 1.8.
struct RoughnessPoint {
    double depth_angstrom = 0.0;  ///< peak-to-valley depth d [Å]
    SlabForce sum;                ///< the cut-off sum [N] and its bound (depth 0: exact, bound 0)
    double ratio_low = 0.0;       ///< F(d)/F(0): the ratio's lower bound (F(0) exact)
    double ratio_high = 0.0;      ///< (F(d) + B(d))/F(0): its upper bound
    double ratio_to_smooth = 0.0; ///< the interval's centre, within (high - low)/2 of the truth
    /// A_eff = A ratio_to_smooth [J]: the Hamaker constant with which a smooth body attracts as
    /// the rough one does (fitted at the slabs' own gap).
    double effective_hamaker = 0.0;
};

/// Figure 1.8: slabs of `layers` layers for each depth [Å] (>= 0): the smooth reference
/// (depth 0, the exact layer sum) first whatever `depths_angstrom` holds, then a cut-off sum
/// on `threads` threads per depth > 0. `progress(done)` is called after each sum.
template <class Progress>
[[nodiscard]] std::vector<RoughnessPoint>
roughness_study(const AtomisticSlabSetup& setup, const std::vector<double>& depths_angstrom,
                int layers, int threads, Progress&& progress) {
    const FccSlab smooth = setup.slab(layers);
    const double exact = smooth_force_of_layers(
        smooth_layer_pair_forces(smooth, setup.gap_angstrom, setup.london_c()), layers);
    std::vector<RoughnessPoint> points{{.depth_angstrom = 0.0,
                                        .sum = {exact, 0.0, 0},
                                        .ratio_low = 1.0,
                                        .ratio_high = 1.0,
                                        .ratio_to_smooth = 1.0,
                                        .effective_hamaker = setup.hamaker_constant}};
    progress(1.0);
    for (const double d : depths_angstrom) {
        if (check::non_negative("depth_angstrom", d, "Å") == 0.0)
            continue;
        const FccSlab lower = setup.slab(layers, d);
        const FccSlab& upper = setup.rough_faces == RoughFaces::both ? lower : smooth;
        RoughnessPoint point{.depth_angstrom = d,
                             .sum = cutoff_slab_force(lower, upper, setup.gap_angstrom,
                                                      setup.london_c(), setup.cutoff_angstrom,
                                                      threads)};
        point.ratio_low = point.sum.force / exact;
        point.ratio_high = (point.sum.force + point.sum.truncation_bound) / exact;
        point.ratio_to_smooth = 0.5 * (point.ratio_low + point.ratio_high);
        point.effective_hamaker = setup.hamaker_constant * point.ratio_to_smooth;
        points.push_back(point);
        progress(static_cast<double>(points.size()));
    }
    return points;
}

/// The smooth slabs against the continuum flat-flat law.
struct ContinuumComparison {
    double finite_pressure = 0.0;    ///< exact finite-slab force / face area [Pa]
    double infinite_pressure = 0.0;  ///< laterally infinite slabs [Pa]
    double continuum_gap = 0.0;      ///< D = gap - a/2 [Å]
    double continuum_pressure = 0.0; ///< A/(6 pi) [1/D^3 - 2/(D+T)^3 + 1/(D+2T)^3] [Pa], T = N a/2
    double matching_gap = 0.0;       ///< the D [Å] at which the continuum equals infinite_pressure
};

/// The comparison at the setup's gap for `layers` >= 1 layers each.
[[nodiscard]] inline ContinuumComparison continuum_comparison(const AtomisticSlabSetup& setup,
                                                              int layers) {
    const FccLattice lattice = setup.lattice();
    const FccSlab slab = setup.slab(layers);
    const auto pair_forces = smooth_layer_pair_forces(slab, setup.gap_angstrom, setup.london_c());
    ContinuumComparison c;
    c.finite_pressure = smooth_force_of_layers(pair_forces, layers) / (slab.face_area() * 1e-20);
    c.infinite_pressure =
        infinite_slab_pressure(lattice, setup.london_c(), setup.gap_angstrom, layers);
    const double thickness = layers * lattice.layer_spacing();
    c.continuum_gap = setup.continuum_gap();
    c.continuum_pressure =
        c.continuum_gap > 0.0
            ? continuum_slab_pressure(setup.hamaker_constant, c.continuum_gap, thickness)
            : 0.0;
    // The continuum pressure falls monotonically with D: bisect on (0, gap].
    double lo = 1e-6 * setup.gap_angstrom, hi = setup.gap_angstrom;
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (continuum_slab_pressure(setup.hamaker_constant, mid, thickness) > c.infinite_pressure
             ? lo
             : hi) = mid;
    }
    c.matching_gap = 0.5 * (lo + hi);
    return c;
}

} // namespace asperity::dem::scenario
