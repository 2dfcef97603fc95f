#pragma once
// The London attraction w(r) = -C/r^6 (1.28) summed over every atom pair of two facing FCC slabs
// (seed ch. 1 §IV.C, Figures 1.5-1.8), fast and with a stated error. Lengths in ångström, C in
// J Å^6; forces are returned in newtons and pressures in pascals (1 J/Å = 1e10 N,
// 1 J/Å^3 = 1e30 Pa). The pair force along the slab normal is f_z = 6 C dz / r^8 (attractive).
//
// Geometry: the upper slab is the mirror image of a slab of the same lattice and lateral sites
// (fcc_slab.hpp; the lower slab itself in the layer sums) across the mid-plane of the gap: its
// face layer lies gap_angstrom (centre to centre) above the lower face, directly over it (atom
// over atom); two rough profiles face each other peak on peak.
//
// Three sums:
// - smooth_layer_pair_forces: exact, for smooth finite slabs. The force between lower layer p
//   and upper layer q depends only on k = p + q (their distance gap + k a/2 and whether they are
//   shifted by (s/2, s/2), i.e. k odd), and a lateral displacement (di, dj) of sites occurs
//   (n - |di|)(n - |dj|) times, so each k costs (2n - 1)^2 terms instead of n^4.
// - cutoff_slab_force: any (rough) slabs; every lower atom sums the upper atoms closer than r_c
//   (found by lattice index, no search). The missing pairs are bounded rigorously: the upper
//   layer q holds at most the sites of an infinite layer, whose attraction beyond r_c is
//   Phi(z) (below) minus its sites inside r_c, every term positive. The truncated sum is a lower
//   bound of the attraction and sum + bound an upper bound; the bound is the exact remainder
//   of laterally infinite smooth slabs, so it is tight for wide smooth slabs and conservative
//   at edges and for rough slabs (it counts deleted atoms as present).
// - infinite_slab_pressure: laterally infinite smooth slabs (no edges), for the continuum limit.
//   An infinite square net of areal density sigma pulls an atom at height z with (Poisson
//   summation over the reciprocal lattice G = (2 pi / s)(m1, m2), the Fourier transform of
//   6 C z/(rho^2 + z^2)^4 by Gradshteyn-Ryzhik 6.565.4)
//     Phi(z) = sigma [2 pi C / z^5 + sum_{G != 0} (pi C G^3 K_3(G z) / (4 z^2)) cos(G . delta)],
//   exponentially convergent (G z >= 2 pi z / s); delta is the net's lateral shift.
//
// The continuum limit (Israelachvili, Intermolecular and Surface Forces, ch. 13): two
// half-spaces of density rho a gap D apart attract with A/(6 pi D^3) per area, A = pi^2 C rho^2;
// slabs of thickness T with A/(6 pi) [1/D^3 - 2/(D + T)^3 + 1/(D + 2T)^3].
#include "asperity/core/error.hpp"
#include "asperity/core/parallel.hpp"
#include "asperity/dem/scenario/fcc_slab.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace asperity::dem::scenario {

inline constexpr double newton_per_joule_per_angstrom = 1e10;
inline constexpr double pascal_per_joule_per_cubic_angstrom = 1e30;

/// London coefficient C = A / (pi^2 rho^2) [J Å^6] from the Hamaker constant A [J] and the
/// number density rho [Å^-3] (Hamaker's A = pi^2 C rho^2).
[[nodiscard]] inline double london_coefficient(double hamaker_constant,
                                               double number_density_per_cubic_angstrom) {
    check::positive("hamaker_constant", hamaker_constant, "J");
    check::positive("number_density", number_density_per_cubic_angstrom, "Å^-3");
    const double rho = number_density_per_cubic_angstrom;
    return hamaker_constant / (std::numbers::pi * std::numbers::pi * rho * rho);
}

/// Number of layer pairs (p, q), 0 <= p, q < layers, with p + q = k.
[[nodiscard]] constexpr int layer_pair_count(int k, int layers) noexcept {
    return k < 0 || k > 2 * layers - 2 ? 0 : std::min(k, 2 * layers - 2 - k) + 1;
}

/// Force [N] between lower layer p and upper layer q with p + q = k, for k = 0 .. 2 layers - 2,
/// exact for the smooth slab `slab` (which must have no roughness) at centre-to-centre gap
/// gap_angstrom [Å] > 0 with London coefficient C [J Å^6] > 0.
[[nodiscard]] inline std::vector<double>
smooth_layer_pair_forces(const FccSlab& slab, double gap_angstrom, double london_c) {
    check::positive("gap_angstrom", gap_angstrom, "Å");
    check::positive("london_coefficient", london_c, "J Å^6");
    check::in_range("roughness_depth_angstrom", slab.roughness().depth_angstrom, 0.0, 0.0);
    const int n = slab.sites_per_row();
    const double s = slab.lattice().site_spacing();
    const double h = slab.lattice().layer_spacing();
    std::vector<double> forces(static_cast<std::size_t>(2 * slab.layers() - 1));
    std::vector<double> weight, square; // per lateral displacement di = -(n-1) .. n-1
    for (int k = 0; k < static_cast<int>(forces.size()); ++k) {
        const double z = gap_angstrom + k * h;
        const double shift = 0.5 * (k % 2);
        weight.clear();
        square.clear();
        for (int d = -(n - 1); d <= n - 1; ++d) {
            weight.push_back(n - std::abs(d));
            square.push_back((d + shift) * s * (d + shift) * s);
        }
        double sum = 0.0;
        for (std::size_t a = 0; a < weight.size(); ++a) {
            double row = 0.0;
            for (std::size_t b = 0; b < weight.size(); ++b) {
                const double r2 = square[a] + square[b] + z * z;
                const double r4 = r2 * r2;
                row += weight[b] / (r4 * r4);
            }
            sum += weight[a] * row;
        }
        forces[static_cast<std::size_t>(k)] =
            6.0 * london_c * z * sum * newton_per_joule_per_angstrom;
    }
    return forces;
}

/// Force [N] between two smooth slabs of `layers` layers each, from the layer-pair forces of
/// slabs at least that thick (smooth_layer_pair_forces).
[[nodiscard]] inline double smooth_force_of_layers(const std::vector<double>& layer_pair_forces,
                                                   int layers) {
    check::in_range("layers", layers, 1, 0.5 * (static_cast<double>(layer_pair_forces.size()) + 1));
    double force = 0.0;
    for (int k = 0; k <= 2 * layers - 2; ++k)
        force += layer_pair_count(k, layers) * layer_pair_forces[static_cast<std::size_t>(k)];
    return force;
}

/// A truncated sum and the bound on what it misses.
struct SlabForce {
    double force = 0.0;            ///< attraction [N] of the pairs closer than the cut-off
    double truncation_bound = 0.0; ///< [N]: true attraction in [force, force + bound]
    std::size_t pair_count = 0;    ///< pairs summed
};

/// Phi [J/Å]: the attraction of one atom by an infinite layer of the lattice at height
/// z_angstrom [Å] > 0 above it, the layer directly over it or (shifted) by (s/2, s/2).
[[nodiscard]] inline double infinite_layer_force(const FccLattice& lattice, double london_c,
                                                 double z_angstrom, bool shifted) {
    check::positive("z_angstrom", z_angstrom, "Å");
    const double z = z_angstrom;
    const double g0 = 2.0 * std::numbers::pi / lattice.site_spacing();
    const int m_max = static_cast<int>(std::ceil(50.0 / (g0 * z))); // K_3(50) ~ 1e-22
    double lattice_terms = 0.0;
    for (int m1 = -m_max; m1 <= m_max; ++m1)
        for (int m2 = -m_max; m2 <= m_max; ++m2) {
            if (m1 == 0 && m2 == 0)
                continue;
            const double g = g0 * std::hypot(m1, m2);
            const double sign = shifted && (m1 + m2) % 2 != 0 ? -1.0 : 1.0;
            lattice_terms += sign * g * g * g * std::cyl_bessel_k(3.0, g * z);
        }
    const double c = london_c;
    return lattice.areal_density() * (2.0 * std::numbers::pi * c / std::pow(z, 5) +
                                      std::numbers::pi * c * lattice_terms / (4.0 * z * z));
}

/// Phi(z) minus its part from the sites closer than cutoff_angstrom [Å] [J/Å]: what an infinite
/// layer at height z_angstrom [Å] adds beyond the cut-off (Phi itself when z >= r_c).
[[nodiscard]] inline double infinite_layer_remainder(const FccLattice& lattice, double london_c,
                                                     double z_angstrom, bool shifted,
                                                     double cutoff_angstrom) {
    const double full = infinite_layer_force(lattice, london_c, z_angstrom, shifted);
    const double z = z_angstrom, rc2 = cutoff_angstrom * cutoff_angstrom;
    if (z * z >= rc2)
        return full;
    const double s = lattice.site_spacing(), shift = shifted ? 0.5 : 0.0;
    const int m = static_cast<int>(std::ceil(std::sqrt(rc2 - z * z) / s)) + 1;
    double inside = 0.0;
    for (int i = -m; i <= m; ++i)
        for (int j = -m; j <= m; ++j) {
            const double x = (i + shift) * s, y = (j + shift) * s;
            const double r2 = x * x + y * y + z * z;
            if (r2 < rc2)
                inside += 6.0 * london_c * z / (r2 * r2 * r2 * r2);
        }
    return std::max(full - inside, 0.0);
}

/// Force between the slab `lower` and the mirror image of `upper` (the same lattice and sites
/// per row; roughness and layers may differ) at centre-to-centre gap gap_angstrom [Å] > 0,
/// summing every pair closer than cutoff_angstrom [Å] (> 0) with London coefficient
/// C [J Å^6] > 0, on `threads` >= 1 threads (the result does not depend on the thread count).
[[nodiscard]] inline SlabForce cutoff_slab_force(const FccSlab& lower, const FccSlab& upper,
                                                 double gap_angstrom, double london_c,
                                                 double cutoff_angstrom, int threads = 1) {
    check::positive("gap_angstrom", gap_angstrom, "Å");
    check::positive("london_coefficient", london_c, "J Å^6");
    check::positive("cutoff_angstrom", cutoff_angstrom, "Å");
    check::in_range("threads", threads, 1, 4096);
    check::in_range("upper_atom_radius_angstrom", upper.lattice().atom_radius_angstrom,
                    lower.lattice().atom_radius_angstrom, lower.lattice().atom_radius_angstrom);
    check::in_range("upper_sites_per_row", upper.sites_per_row(), lower.sites_per_row(),
                    lower.sites_per_row());
    const int n = lower.sites_per_row();
    const int layers = lower.layers(), upper_layers = upper.layers();
    const double s = lower.lattice().site_spacing();
    const double h = lower.lattice().layer_spacing();
    const double rc = cutoff_angstrom;
    const double rc2 = rc * rc;
    // The bound per lower atom of layer p: sum over upper layers q of the infinite layer's
    // remainder beyond r_c at distance gap + (p + q) h.
    std::vector<double> remainder(static_cast<std::size_t>(layers + upper_layers - 1));
    for (std::size_t k = 0; k < remainder.size(); ++k)
        remainder[k] = infinite_layer_remainder(
            lower.lattice(), london_c, gap_angstrom + static_cast<double>(k) * h, k % 2 != 0, rc);
    std::vector<double> layer_bound(static_cast<std::size_t>(layers), 0.0);
    for (int p = 0; p < layers; ++p)
        for (int q = 0; q < upper_layers; ++q)
            layer_bound[static_cast<std::size_t>(p)] += remainder[static_cast<std::size_t>(p + q)];

    std::vector<double> row_force(static_cast<std::size_t>(n)), row_bound(row_force.size());
    std::vector<std::size_t> row_pairs(row_force.size());
    ASPERITY_OMP_PARALLEL_FOR(threads)
    for (int i = 0; i < n; ++i) {
        double force = 0.0, bound = 0.0;
        std::size_t pairs = 0;
        for (int p = 0; p < layers; ++p)
            for (int j = 0; j < n; ++j) {
                if (!lower.present(i, j, p))
                    continue;
                bound += layer_bound[static_cast<std::size_t>(p)];
                for (int q = 0; q < upper_layers; ++q) {
                    const double dz = gap_angstrom + (p + q) * h;
                    if (dz >= rc)
                        break;
                    const double reach = std::sqrt(rc2 - dz * dz) / s; // in site spacings
                    const double shift = 0.5 * ((q % 2) - (p % 2));    // upper minus lower
                    const int i_lo = std::max(0, static_cast<int>(std::ceil(i - shift - reach)));
                    const int i_hi =
                        std::min(n - 1, static_cast<int>(std::floor(i - shift + reach)));
                    const int j_lo = std::max(0, static_cast<int>(std::ceil(j - shift - reach)));
                    const int j_hi =
                        std::min(n - 1, static_cast<int>(std::floor(j - shift + reach)));
                    double sum = 0.0;
                    for (int iu = i_lo; iu <= i_hi; ++iu) {
                        const double dx = (iu - i + shift) * s;
                        for (int ju = j_lo; ju <= j_hi; ++ju) {
                            const double dy = (ju - j + shift) * s;
                            const double r2 = dx * dx + dy * dy + dz * dz;
                            if (r2 >= rc2 || !upper.present(iu, ju, q))
                                continue;
                            const double r4 = r2 * r2;
                            sum += 1.0 / (r4 * r4);
                            ++pairs;
                        }
                    }
                    force += 6.0 * london_c * dz * sum;
                }
            }
        row_force[static_cast<std::size_t>(i)] = force;
        row_bound[static_cast<std::size_t>(i)] = bound;
        row_pairs[static_cast<std::size_t>(i)] = pairs;
    }
    SlabForce total;
    for (std::size_t i = 0; i < row_force.size(); ++i) {
        total.force += row_force[i] * newton_per_joule_per_angstrom;
        total.truncation_bound += row_bound[i] * newton_per_joule_per_angstrom;
        total.pair_count += row_pairs[i];
    }
    return total;
}

/// Attraction per area [Pa] of two laterally infinite smooth slabs of `layers` >= 1 layers at
/// centre-to-centre gap gap_angstrom [Å] > 0 (faces atom over atom), London coefficient
/// C [J Å^6].
[[nodiscard]] inline double infinite_slab_pressure(const FccLattice& lattice, double london_c,
                                                   double gap_angstrom, int layers) {
    check::positive("gap_angstrom", gap_angstrom, "Å");
    check::in_range("layers", layers, 1, 1e9);
    double per_atom = 0.0;
    for (int k = 0; k <= 2 * layers - 2; ++k)
        per_atom += layer_pair_count(k, layers) *
                    infinite_layer_force(lattice, london_c,
                                         gap_angstrom + k * lattice.layer_spacing(), k % 2 != 0);
    return lattice.areal_density() * per_atom * pascal_per_joule_per_cubic_angstrom;
}

/// The continuum's attraction per area [Pa] between two slabs of thickness thickness_angstrom
/// [Å] (> 0; infinity for half-spaces) a gap gap_angstrom [Å] > 0 apart, Hamaker constant A [J].
[[nodiscard]] inline double continuum_slab_pressure(double hamaker_constant, double gap_angstrom,
                                                    double thickness_angstrom) {
    check::positive("hamaker_constant", hamaker_constant, "J");
    check::positive("gap_angstrom", gap_angstrom, "Å");
    if (!(thickness_angstrom > 0.0))
        throw InvalidParameter("thickness_angstrom", thickness_angstrom, "(0, inf] Å");
    const double d = gap_angstrom, t = thickness_angstrom;
    const double shape =
        1.0 / (d * d * d) - 2.0 / std::pow(d + t, 3) + 1.0 / std::pow(d + 2 * t, 3);
    return hamaker_constant * shape / (6.0 * std::numbers::pi) *
           pascal_per_joule_per_cubic_angstrom;
}

} // namespace asperity::dem::scenario
