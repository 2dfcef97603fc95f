#pragma once
// The dynamic angle of repose of a quasi-2D drum (seed ch. 2 §II.B and §IV): a straight line
// fitted to the central 40 % of the free surface.
//
// Frame (as scenario/drum_ring.hpp): the drum axis is +y, the drum's cross-section is the x-z
// plane centred on x = z = 0 with inner radius R, gravity along -z, periodic depth L along y.
//
// Free surface, exactly: the disk's bounding square is cut into columns of width w (about 2 d)
// along x and bins of height h (about d / 2) along z. Each free particle adds to the column of
// its centre the part of its volume inside each bin's z-slab (observe::sphere_slab_volume), so
// the solid fraction of a bin is that volume over w h L. Only bins whose four corners lie inside
// the disk count. The bulk solid fraction phi_b is the median over the counted bins with a
// solid fraction above 0.05 (in a drum about half full most occupied bins are bulk). In each
// column, scanning down from the top, the first counted bin with phi >= phi_b / 2 (below a
// counted bin with less: a column whose topmost counted bin is already that dense, where the
// bed reaches the wall, has no surface point) locates the surface to within a bin. Its height
// is then the height of the equivalent bulk bed: z_0 + (integral of phi dz from z_0 up) / phi_b,
// with z_0 the bottom of the bin two below it (one diameter for h = d / 2, inside the bulk). For
// a sharp flat surface this is the level where phi drops to phi_b / 2; for a tilted one it is
// the column's mean surface height (a half-fraction crossing is biased by the tilt within a
// column, by up to 0.6 degree at 35 degrees on the tests' lattice beds).
// Central 40 %: of the columns with a surface point, those whose centre lies within 0.2 of the
// x-extent of these columns from its middle (the seed kept "only the central 40 % of the edge",
// ch. 2 §II.B). The angle is atan |slope| of the least-squares line height = a + slope x.
#include "asperity/core/error.hpp"
#include "asperity/dem/observe/sphere_slab_volume.hpp"
#include "asperity/dem/particles/particle_store.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace asperity::dem::observe {

/// How the free surface is sampled. Every length in metres.
struct FreeSurfaceGrid {
    double drum_radius = 0.0;      ///< inner radius R [m] of the drum, > 0
    double depth = 0.0;            ///< periodic length L [m] along the axis, > 0
    double column_width = 0.0;     ///< w [m], about 2 particle diameters, (0, R]
    double bin_height = 0.0;       ///< h [m], about half a particle diameter, (0, R]
    double central_fraction = 0.4; ///< part of the surface's extent fitted, (0, 1]
};

/// The free surface: one point per column that has one (centre x [m], height z [m]).
struct FreeSurface {
    std::vector<double> x, height;
    double bulk_solid_fraction = 0.0; ///< phi_b [-]
};

/// The straight-line fit to the central part of the free surface.
struct AngleOfRepose {
    double angle_degrees = 0.0;    ///< atan |slope| [degrees]
    double slope = 0.0;            ///< dz/dx [-] of the fitted line
    double intercept = 0.0;        ///< z [m] of the line at x = 0
    std::size_t points = 0;        ///< surface points fitted
    double x_lo = 0.0, x_hi = 0.0; ///< the fitted x-range [m]
};

/// The free surface of the free particles of `p` (see the file comment).
[[nodiscard]] inline FreeSurface free_surface(const ParticleStore& p, const FreeSurfaceGrid& g) {
    check::positive("drum_radius", g.drum_radius, "m");
    check::positive("depth", g.depth, "m");
    check::in_range("column_width", g.column_width, 1e-300, g.drum_radius);
    check::in_range("bin_height", g.bin_height, 1e-300, g.drum_radius);
    const double r = g.drum_radius;
    const auto columns = static_cast<std::size_t>(std::floor(2.0 * r / g.column_width));
    const auto bins = static_cast<std::size_t>(std::ceil(2.0 * r / g.bin_height));
    std::vector<double> volume(columns * bins, 0.0);
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i) {
        if (!p.is_free(i))
            continue;
        const Vec3& x = p.position(i);
        const double a = p.radius(i);
        const double c = std::floor((x.x() + r) / g.column_width);
        if (c < 0.0 || c >= static_cast<double>(columns))
            continue;
        const double b_lo = std::max(0.0, std::floor((x.z() - a + r) / g.bin_height));
        const double b_hi =
            std::min(static_cast<double>(bins) - 1.0, std::floor((x.z() + a + r) / g.bin_height));
        for (double b = b_lo; b <= b_hi; b += 1.0) {
            const double lo = -r + b * g.bin_height;
            volume[static_cast<std::size_t>(c) * bins + static_cast<std::size_t>(b)] +=
                sphere_slab_volume(x.z(), a, lo, lo + g.bin_height);
        }
    }
    const double bin_volume = g.column_width * g.bin_height * g.depth;
    const auto inside = [&](std::size_t c, std::size_t b) {
        const double x0 = -r + static_cast<double>(c) * g.column_width, x1 = x0 + g.column_width;
        const double z0 = -r + static_cast<double>(b) * g.bin_height, z1 = z0 + g.bin_height;
        const double xx = std::max(x0 * x0, x1 * x1), zz = std::max(z0 * z0, z1 * z1);
        return xx + zz <= r * r;
    };
    std::vector<double> occupied;
    for (std::size_t c = 0; c < columns; ++c)
        for (std::size_t b = 0; b < bins; ++b)
            if (inside(c, b) && volume[c * bins + b] / bin_volume > 0.05)
                occupied.push_back(volume[c * bins + b] / bin_volume);
    FreeSurface s;
    if (occupied.empty())
        return s;
    const auto middle = occupied.begin() + static_cast<std::ptrdiff_t>(occupied.size() / 2);
    std::nth_element(occupied.begin(), middle, occupied.end());
    s.bulk_solid_fraction = *middle;
    const double half = 0.5 * s.bulk_solid_fraction;
    // the integral starts this many bins below the half-fraction bin: one particle diameter
    // for h = d / 2, inside the bulk
    constexpr std::size_t reference_bins = 2;
    for (std::size_t c = 0; c < columns; ++c) {
        // the first counted bin from the top with phi >= half, below a counted bin
        std::size_t first = bins;
        bool above_seen = false;
        for (std::size_t b = bins; b-- > 0;) {
            if (!inside(c, b))
                continue;
            if (volume[c * bins + b] / bin_volume >= half) {
                if (above_seen)
                    first = b;
                break;
            }
            above_seen = true;
        }
        if (first == bins || first < reference_bins || !inside(c, first - reference_bins))
            continue;
        const std::size_t base = first - reference_bins;
        double solid = 0.0; // integral of phi dz from the base up [m]
        for (std::size_t b = base; b < bins; ++b)
            if (inside(c, b))
                solid += volume[c * bins + b] / bin_volume * g.bin_height;
        s.x.push_back(-r + (static_cast<double>(c) + 0.5) * g.column_width);
        s.height.push_back(-r + static_cast<double>(base) * g.bin_height +
                           solid / s.bulk_solid_fraction);
    }
    return s;
}

/// The straight line fitted to the central `central_fraction` of a free surface; throws
/// InvalidParameter when fewer than 2 points lie there.
[[nodiscard]] inline AngleOfRepose fit_angle_of_repose(const FreeSurface& s,
                                                       double central_fraction = 0.4) {
    check::in_range("central_fraction", central_fraction, 1e-300, 1.0);
    AngleOfRepose a;
    if (s.x.empty())
        throw InvalidParameter("free surface points", 0.0, "[2, inf) (no free surface found)");
    const auto [lo, hi] = std::minmax_element(s.x.begin(), s.x.end());
    const double mid = 0.5 * (*lo + *hi), half = 0.5 * central_fraction * (*hi - *lo);
    a.x_lo = mid - half;
    a.x_hi = mid + half;
    double n = 0, sx = 0, sz = 0, sxx = 0, sxz = 0;
    for (std::size_t k = 0; k < s.x.size(); ++k)
        if (s.x[k] >= a.x_lo && s.x[k] <= a.x_hi) {
            n += 1;
            sx += s.x[k];
            sz += s.height[k];
            sxx += s.x[k] * s.x[k];
            sxz += s.x[k] * s.height[k];
        }
    a.points = static_cast<std::size_t>(n);
    const double det = n * sxx - sx * sx;
    if (n < 2 || !(det > 0.0))
        throw InvalidParameter("free surface points in the central part", n, "[2, inf)");
    a.slope = (n * sxz - sx * sz) / det;
    a.intercept = (sz - a.slope * sx) / n;
    a.angle_degrees = std::atan(std::abs(a.slope)) * 180.0 / std::numbers::pi;
    return a;
}

/// free_surface then fit_angle_of_repose with g.central_fraction.
[[nodiscard]] inline AngleOfRepose angle_of_repose(const ParticleStore& p,
                                                   const FreeSurfaceGrid& g) {
    return fit_angle_of_repose(free_surface(p, g), g.central_fraction);
}

} // namespace asperity::dem::observe
