#pragma once
// The wall of the seed's quasi-2D rotating drum (ch. 2 §IV, ch. 3 §II.B): a closed ring of wall
// particles "that held a fixed radial position but rotated as an entire ring", periodic along
// the drum axis.
//
// Frame: the axis is +y, the ring lies in the x-z plane centred on x = z = 0, the periodic depth
// is 0 <= y < depth. The inner diameter D is the touching diameter (a free particle at the
// wall touches the wall particles' inner side), so the wall centres sit on the radius
// (D + d_w) / 2. Each row holds the largest number n of wall particles whose chord spacing
// 2 R_c sin(pi / n) is at least d_w (neighbours touch or nearly); rows are as many as fit the
// depth evenly with a pitch of at most d_w, rows = ceil(depth / d_w), at y = (k + 1/2) pitch,
// and odd rows are turned by half a spacing (pi / n), so the ring has no straight gap.
#include "asperity/core/error.hpp"
#include "asperity/dem/insert/sphere.hpp"

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace asperity::dem::scenario {

/// The ring's size. Every length in metres.
struct DrumRingGeometry {
    double inner_diameter = 0.0; ///< D [m], the touching diameter, > 2 d_w
    double wall_diameter = 0.0;  ///< d_w [m] of every wall particle, > 0
    double depth = 0.0;          ///< periodic length along the axis [m], > 0
};

/// Where the wall particles go (drum_ring_layout).
struct DrumRingLayout {
    double ring_radius = 0.0; ///< R_c = (D + d_w) / 2 [m], of the wall centres
    std::size_t rows = 0;     ///< ceil(depth / d_w)
    std::size_t per_row = 0;  ///< largest n with 2 R_c sin(pi / n) >= d_w
    double row_pitch = 0.0;   ///< depth / rows [m]
};

/// The layout of a ring; throws InvalidParameter for non-positive sizes or D <= 2 d_w.
[[nodiscard]] inline DrumRingLayout drum_ring_layout(const DrumRingGeometry& g) {
    check::positive("wall_diameter", g.wall_diameter, "m");
    check::positive("depth", g.depth, "m");
    check::positive("inner_diameter", g.inner_diameter, "m");
    check::at_least("inner_diameter", g.inner_diameter, 2.0 * g.wall_diameter, "2 wall_diameter");
    DrumRingLayout l;
    l.ring_radius = 0.5 * (g.inner_diameter + g.wall_diameter);
    l.rows = static_cast<std::size_t>(std::ceil(g.depth / g.wall_diameter - 1e-9));
    l.row_pitch = g.depth / static_cast<double>(l.rows);
    // sin(pi / n) >= d_w / (2 R_c)  <=>  n <= pi / asin(d_w / (2 R_c))
    l.per_row = static_cast<std::size_t>(
        std::floor(std::numbers::pi / std::asin(g.wall_diameter / (2.0 * l.ring_radius)) + 1e-9));
    return l;
}

/// The wall particles' centres and radii (type `type`), row by row.
[[nodiscard]] inline std::vector<insert::Sphere> drum_ring_sites(const DrumRingGeometry& g,
                                                                 int type = 1) {
    const DrumRingLayout l = drum_ring_layout(g);
    std::vector<insert::Sphere> sites;
    sites.reserve(l.rows * l.per_row);
    const double spacing = 2.0 * std::numbers::pi / static_cast<double>(l.per_row);
    for (std::size_t k = 0; k < l.rows; ++k) {
        const double y = (static_cast<double>(k) + 0.5) * l.row_pitch;
        const double turn = (k % 2 == 1) ? 0.5 * spacing : 0.0;
        for (std::size_t j = 0; j < l.per_row; ++j) {
            const double phi = turn + spacing * static_cast<double>(j);
            sites.push_back({Vec3(l.ring_radius * std::cos(phi), y, l.ring_radius * std::sin(phi)),
                             0.5 * g.wall_diameter, type});
        }
    }
    return sites;
}

} // namespace asperity::dem::scenario
