// The angle of repose observable on synthetic beds of known shape: a drum of radius 30 mm filled
// below a plane through its centre tilted by a known angle (spheres of 1.2 mm, centres on a fine
// grid, tilted_bed) gives that angle to 0.1 degree, whichever way it tilts; a flat bed gives 0
// with its surface where the centres end; an empty drum has no surface.
#include "asperity/dem/observe/angle_of_repose.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

using namespace asperity;
using namespace asperity::dem;

namespace {

constexpr double R = 0.03, d = 1.2e-3;

// Spheres of diameter d (overlaps allowed: the observable only sums volumes) with centres on a
// fine square grid in x-z (spacing d / 10, shifted by a phase in [0, 1) of it) below the plane
// z = tan(theta) x through the drum's centre, inside the drum; along y they all sit at 0, and
// the depth `depth_for_bulk` makes the bulk solid fraction 0.6.
constexpr double spacing = d / 10;
constexpr double depth_for_bulk = std::numbers::pi / 6 * d * d * d / (spacing * spacing) / 0.6;

ParticleStore tilted_bed(double theta_degrees, double phase) {
    const double t = std::tan(theta_degrees * std::numbers::pi / 180.0);
    const int n = static_cast<int>(R / spacing) + 1;
    ParticleStore p;
    for (int i = -n; i <= n; ++i)
        for (int k = -n; k <= n; ++k) {
            const Vec3 c((i + phase) * spacing, 0.0, (k + phase) * spacing);
            if (std::hypot(c.x(), c.z()) > R - d / 2 || c.z() > t * c.x())
                continue;
            ParticleSpec s;
            s.radius = d / 2;
            s.density = 7900;
            s.position = c;
            p.add(s);
        }
    return p;
}

observe::FreeSurfaceGrid grid() {
    observe::FreeSurfaceGrid g;
    g.drum_radius = R;
    g.depth = depth_for_bulk;
    g.column_width = 2 * d;
    g.bin_height = d / 2;
    return g;
}

} // namespace

TEST_CASE("a bed tilted by a known angle gives it to 0.1 degree") {
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> phase(0.0, 1.0);
    for (const double theta : {5.0, 17.0, 24.7, 35.0}) {
        for (int k = 0; k < 3; ++k) {
            const auto a = observe::angle_of_repose(tilted_bed(theta, phase(random)), grid());
            CAPTURE(theta);
            CHECK(std::abs(a.angle_degrees - theta) < 0.1);
            CHECK(a.slope > 0);
            CHECK(a.points >= 4);
            // the fitted range is the central 40 % of the surface's extent (about the chord)
            CHECK(a.x_hi - a.x_lo ==
                  doctest::Approx(0.4 * 2 * R * std::cos(theta * std::numbers::pi / 180))
                      .epsilon(0.15));
        }
        // mirrored: the same angle, the other slope
        ParticleStore m = tilted_bed(theta, 0.37);
        for (ParticleStore::Index i = 0; i < m.owned_count(); ++i)
            m.position(i).x() = -m.position(i).x();
        const auto a = observe::angle_of_repose(m, grid());
        CHECK(a.slope < 0);
        CHECK(std::abs(a.angle_degrees - theta) < 0.1);
    }
}

TEST_CASE("a flat bed has angle 0 and its surface at the top of the spheres") {
    const auto s = observe::free_surface(tilted_bed(0.0, 0.5), grid());
    REQUIRE(s.x.size() > 10);
    CHECK(s.bulk_solid_fraction == doctest::Approx(0.6).epsilon(0.05));
    const auto a = observe::fit_angle_of_repose(s);
    CHECK(a.angle_degrees < 1e-9);
    // the centres fill z < 0 (the top row at -spacing / 2), so the solid fraction falls from
    // phi_b to 0 over -r < z < r and the equivalent bulk bed ends at z = 0
    CHECK(std::abs(a.intercept) < 0.03 * d);
}

TEST_CASE("an empty drum and bad grids are refused") {
    const ParticleStore empty;
    CHECK_THROWS_AS((void)observe::angle_of_repose(empty, grid()), InvalidParameter);
    auto g = grid();
    g.column_width = 0;
    CHECK_THROWS_AS((void)observe::free_surface(tilted_bed(10, 0.1), g), InvalidParameter);
    g = grid();
    g.drum_radius = -1;
    CHECK_THROWS_AS((void)observe::free_surface(tilted_bed(10, 0.1), g), InvalidParameter);
}
