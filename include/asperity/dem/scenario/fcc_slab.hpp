#pragma once
// A finite FCC slab of touching spheres with its (001) face up, optionally roughened by a
// sinusoidal egg-crate profile (seed ch. 1 §IV.C, Figures 1.5 and 1.7). Lengths in ångström
// (the names say so); the slab is the input of london_slab_sum.hpp.
//
// Lattice: spheres of radius r touch along the FCC <110> face diagonals, so the nearest-neighbour
// distance is 2r and the cubic lattice constant is a = 2 sqrt(2) r (3.96 Å for the seed's
// r = 1.4 Å; gold's measured a is 4.08 Å, i.e. r = 1.44 Å). Seen along [001] every layer is a
// square net of spacing s = 2r (its rows along <110>), consecutive layers are a/2 = sqrt(2) r
// apart and shifted by (s/2, s/2); the number density is rho = 4/a^3.
//
// Site (i, j) of layer p (p = 0 is the face, p grows into the slab), i, j = 0 .. n-1, sits at
// x = (i + (p mod 2)/2) s, y = (j + (p mod 2)/2) s, a depth p a/2 below the face.
//
// Roughness (Figure 1.7): atoms are deleted above the surface
//   depth_removed(x, y) = (d/2) [1 - sin(2 pi x / lambda) sin(2 pi y / lambda)],
// d the peak-to-valley depth and lambda the period: an atom is kept when its depth below the
// face is at least depth_removed at its lateral position. Peaks keep the full face (d = 0 is the
// smooth slab); the profile's rms about its mean is d/4.
#include "asperity/core/error.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

namespace asperity::dem::scenario {

/// The sinusoidal roughness of Figure 1.7; depth 0 is an atomically smooth face.
struct SinusoidalRoughness {
    double depth_angstrom = 0.0;  ///< d [Å], peak to valley, >= 0
    double period_angstrom = 1.0; ///< lambda [Å] in x and y, > 0

    /// Depth [Å] below the face removed at lateral position (x, y) [Å].
    [[nodiscard]] double removed_depth(double x_angstrom, double y_angstrom) const noexcept {
        const double k = 2.0 * std::numbers::pi / period_angstrom;
        return 0.5 * depth_angstrom * (1.0 - std::sin(k * x_angstrom) * std::sin(k * y_angstrom));
    }
};

/// The lattice of touching spheres of one radius (see the header comment).
struct FccLattice {
    double atom_radius_angstrom = 1.4; ///< r [Å], > 0

    /// Nearest-neighbour distance = in-layer site spacing s = 2r [Å].
    [[nodiscard]] constexpr double site_spacing() const noexcept {
        return 2.0 * atom_radius_angstrom;
    }
    /// Cubic lattice constant a = 2 sqrt(2) r [Å].
    [[nodiscard]] constexpr double lattice_constant() const noexcept {
        return 2.0 * std::numbers::sqrt2 * atom_radius_angstrom;
    }
    /// Distance between (001) layers a/2 [Å]; also the circumradius of the Wigner-Seitz cell.
    [[nodiscard]] constexpr double layer_spacing() const noexcept {
        return 0.5 * lattice_constant();
    }
    /// Atoms per area of one layer, 1/s^2 [Å^-2].
    [[nodiscard]] constexpr double areal_density() const noexcept {
        return 1.0 / (site_spacing() * site_spacing());
    }
    /// rho = 4/a^3 [Å^-3].
    [[nodiscard]] constexpr double number_density() const noexcept {
        const double a = lattice_constant();
        return 4.0 / (a * a * a);
    }
};

/// A finite slab: n x n sites per layer, a number of layers, and which sites hold an atom.
class FccSlab {
public:
    /// atom_radius [Å] > 0; side [Å] >= 2r (n = round(side / 2r) sites per row); layers >= 1;
    /// roughness depth [Å] >= 0 and period [Å] > 0.
    static FccSlab make(double atom_radius_angstrom, double side_angstrom, int layers,
                        SinusoidalRoughness roughness = {}) {
        check::positive("atom_radius_angstrom", atom_radius_angstrom, "Å");
        const FccLattice lattice{atom_radius_angstrom};
        check::at_least("side_angstrom", side_angstrom, lattice.site_spacing(),
                        "one atomic diameter");
        check::finite("side_angstrom", side_angstrom);
        check::in_range("layers", layers, 1, 100000);
        check::non_negative("roughness_depth_angstrom", roughness.depth_angstrom, "Å");
        check::positive("roughness_period_angstrom", roughness.period_angstrom, "Å");
        const auto n = static_cast<int>(std::lround(side_angstrom / lattice.site_spacing()));
        return FccSlab(lattice, n, layers, roughness);
    }

    [[nodiscard]] const FccLattice& lattice() const noexcept { return lattice_; }
    [[nodiscard]] const SinusoidalRoughness& roughness() const noexcept { return roughness_; }
    [[nodiscard]] int sites_per_row() const noexcept { return n_; }
    [[nodiscard]] int layers() const noexcept { return layers_; }
    /// The slab's lateral side n s [Å] and face area (n s)^2 [Å^2].
    [[nodiscard]] double side() const noexcept { return n_ * lattice_.site_spacing(); }
    [[nodiscard]] double face_area() const noexcept { return side() * side(); }

    /// Lateral coordinate [Å] of site index i in layer p.
    [[nodiscard]] double lateral(int i, int layer) const noexcept {
        return (i + 0.5 * (layer % 2)) * lattice_.site_spacing();
    }
    /// Whether site (i, j) of layer p holds an atom (0 <= i, j < n, 0 <= p < layers).
    [[nodiscard]] bool present(int i, int j, int layer) const noexcept {
        return present_[index(i, j, layer)] != 0;
    }
    /// The number of atoms.
    [[nodiscard]] std::size_t atom_count() const noexcept {
        std::size_t count = 0;
        for (const auto p : present_)
            count += p;
        return count;
    }
    /// The same slab with `layers` layers (same sites, same roughness).
    [[nodiscard]] FccSlab with_layers(int layers) const {
        return make(lattice_.atom_radius_angstrom, side(), layers, roughness_);
    }

private:
    FccSlab(FccLattice lattice, int n, int layers, SinusoidalRoughness roughness)
        : lattice_(lattice), roughness_(roughness), n_(n), layers_(layers),
          present_(static_cast<std::size_t>(n) * n * layers, 1) {
        if (roughness.depth_angstrom == 0.0)
            return;
        for (int p = 0; p < layers; ++p)
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    present_[index(i, j, p)] =
                        p * lattice.layer_spacing() >=
                        roughness.removed_depth(lateral(i, p), lateral(j, p));
    }
    [[nodiscard]] std::size_t index(int i, int j, int layer) const noexcept {
        return (static_cast<std::size_t>(layer) * n_ + i) * n_ + j;
    }

    FccLattice lattice_;
    SinusoidalRoughness roughness_;
    int n_;
    int layers_;
    std::vector<std::uint8_t> present_;
};

} // namespace asperity::dem::scenario
