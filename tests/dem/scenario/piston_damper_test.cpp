// The piston-damper builder (ch. 4 §IV.C) against a layout worked by hand: a 10 x 10 grid of
// 100 um wall particles with a hole of 250 um keeps the particles whose centre is at least
// 300 um = 3 d_w from the axis. Centre offsets are half-integers (a, b) d_w; per quadrant the
// 8 with a^2 + b^2 < 9 go ((1/2, 1/2), (1/2, 3/2), (3/2, 1/2), (3/2, 3/2), (1/2, 5/2), (5/2, 1/2),
// (3/2, 5/2), (5/2, 3/2)): 100 - 32 = 68 disc particles, the nearest at (5/2, 5/2) or (1/2, 7/2),
// sqrt(12.5) d_w from the axis, so the hole's clear radius is (sqrt(12.5) - 1/2) 100 um.
// Then the unit runs: the disc follows A sin(2 pi f t) and the end walls stay at 0 and H.
#include "asperity/dem/scenario/piston_damper.hpp"
#include "asperity/dem/scenario/piston_damper_material.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::dem::scenario;

namespace {
constexpr double pi = std::numbers::pi;
}

TEST_CASE("the default unit: disc, hole, walls and fill") {
    std::mt19937_64 random(7);
    const PistonDamperGeometry g;
    const auto [p, cell] = piston_damper_layout(g, random);
    const double dw = 100e-6, height = 2 * 500e-6 + dw;
    CHECK(cell.hi.x() == doctest::Approx(1e-3).epsilon(1e-14));
    CHECK(cell.hi.y() == doctest::Approx(1e-3).epsilon(1e-14));
    CHECK(cell.hi.z() == doctest::Approx(height).epsilon(1e-14));
    CHECK(cell.disc_z == doctest::Approx(0.5 * height).epsilon(1e-14));
    CHECK(cell.disc_particles == 68);
    const double clear = (std::sqrt(12.5) - 0.5) * dw;
    CHECK(cell.hole_clear_radius == doctest::Approx(clear).epsilon(1e-12));
    CHECK(cell.disc_area == doctest::Approx(1e-6 - pi * clear * clear).epsilon(1e-12));
    const double v_free = 1e-6 * height - 68 * pi / 6 * dw * dw * dw;
    const double v_p = pi / 6 * std::pow(80e-6, 3);
    CHECK(cell.free_volume == doctest::Approx(v_free).epsilon(1e-12));
    const auto n = static_cast<std::size_t>(std::llround(0.45 * v_free / v_p));
    CHECK(cell.free_particles == n);
    CHECK(std::abs(cell.solid_fraction - 0.45) <= v_p / v_free);

    std::size_t disc = 0, free = 0, hole_rim = 0;
    std::vector<Vec3> centres;
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i) {
        const Vec3 x = p.position(i);
        if (!p.is_free(i)) {
            ++disc;
            CHECK(p.group(i) == PistonDamperCell::disc_group);
            CHECK(p.radius(i) == 50e-6);
            CHECK(x.z() == doctest::Approx(0.5 * height).epsilon(1e-14));
            const double rho = std::hypot(x.x() - 0.5e-3, x.y() - 0.5e-3);
            CHECK(rho - 50e-6 >= 250e-6);
            if (rho - 50e-6 < clear + 1e-12)
                ++hole_rim;
        } else {
            ++free;
            CHECK(p.type(i) == PistonDamperCell::particle_type);
            CHECK(p.radius(i) == 40e-6);
            CHECK(p.mass(i) == doctest::Approx(2700 * v_p).epsilon(1e-12));
            // in a chamber: below the disc's lower face or above its upper face, off the walls
            const bool lower = x.z() + 40e-6 <= 500e-6 && x.z() - 40e-6 >= 0.0;
            const bool upper = x.z() - 40e-6 >= 600e-6 && x.z() + 40e-6 <= height;
            CHECK((lower || upper));
            centres.push_back(x);
        }
    }
    CHECK(disc == 68);
    CHECK(free == n);
    CHECK(hole_rim == 12); // per quadrant (5/2, 5/2), (1/2, 7/2) and (7/2, 1/2)
    // no two free particles overlap, periodic images included
    double closest = 1.0;
    for (std::size_t a = 0; a < centres.size(); ++a)
        for (std::size_t b = a + 1; b < centres.size(); ++b) {
            Vec3 r = centres[a] - centres[b];
            for (int k = 0; k < 2; ++k)
                r[k] -= 1e-3 * std::round(r[k] / 1e-3);
            closest = std::min(closest, r.norm());
        }
    CHECK(closest >= 80e-6);
}

TEST_CASE("bad units are refused with the parameter's name") {
    std::mt19937_64 random(1);
    const auto refused = [&](PistonDamperGeometry g, const char* name) {
        CHECK_THROWS_WITH_AS((void)piston_damper_layout(g, random), doctest::Contains(name),
                             InvalidParameter);
    };
    PistonDamperGeometry g;
    g.solid_fraction = 0.7;
    refused(g, "solid_fraction");
    g = {};
    g.hole_radius = 50e-6; // smaller than a particle
    refused(g, "hole_radius");
    g = {};
    g.hole_radius = 450e-6; // no ring left
    refused(g, "hole_radius");
    g = {};
    g.particle_diameter = 40e-6; // falls through the disc's grid
    refused(g, "particle_diameter");
    g = {};
    g.chamber_height = 100e-6;
    refused(g, "chamber_height");
    g = {};
    g.cell_width = 2;
    refused(g, "cell_width");
}

TEST_CASE("the unit runs: the disc oscillates, the end walls stay") {
    std::mt19937_64 random(5);
    PistonDamperGeometry g;
    g.solid_fraction = 0.2;
    auto [store, cell] = piston_damper_layout(g, random);
    const AdhesivePowderMaterial material;
    SimulationConfig config;
    config.time_step = AdhesivePowderMaterial::seed_time_step;
    config.time_step_check = TimeStepCheck::rayleigh(store, material.elastic());
    // Rayleigh step (1.19, 1.20) of R = 40 um worked by hand: pi d / (2 lambda) sqrt(rho / G).
    const double lambda = 0.1631 * 0.33 + 0.8766;
    CHECK(config.time_step_check.reference ==
          doctest::Approx(pi * 80e-6 / (2 * lambda) * std::sqrt(2700 / 25.92e9)).epsilon(1e-12));
    const double amplitude = 50e-6, f = 700.0;
    auto sim = make_piston_damper<PistonDamperModel>(
        std::move(store), cell, piston_damper_table(material), config, 10e-6, amplitude, f);
    CHECK(sim.wall<2>().members().size() == 68);
    CHECK(sim.wall<0>().point().z() == 0.0);
    CHECK(sim.wall<1>().point().z() == doctest::Approx(cell.hi.z()).epsilon(1e-14));
    sim.run(300);
    const double t = sim.time(), w = 2 * pi * f;
    CHECK(t == doctest::Approx(300 * 2e-9).epsilon(1e-12));
    CHECK(disc_position(sim) == doctest::Approx(amplitude * std::sin(w * t)).epsilon(1e-12));
    for (const auto i : sim.wall<2>().members()) {
        CHECK(sim.particles().position(i).z() ==
              doctest::Approx(cell.disc_z + amplitude * std::sin(w * t)).epsilon(1e-12));
        CHECK(sim.particles().velocity(i).z() ==
              doctest::Approx(amplitude * w * std::cos(w * t)).epsilon(1e-12));
    }
    CHECK(std::isfinite(disc_force(sim)));
    CHECK_THROWS_WITH_AS((void)make_piston_damper<PistonDamperModel>(sim.particles(), cell,
                                                                     piston_damper_table(material),
                                                                     config, 10e-6, 400e-6, f),
                         doctest::Contains("amplitude"), InvalidParameter);
}
