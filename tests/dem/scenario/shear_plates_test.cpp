// The sheared-plates builder: the seed's cell (ch. 3 §II.B) has 80 wall particles per plate
// (20 x 4 of 1.5 mm on a touching square grid), a 30 mm x 6 mm periodic box and 800 free
// particles of 1.2 mm +-5 % in a column of the requested solid fraction (computed here from
// <d^3> by Simpson's rule); bad cells are refused naming the parameter. Then the cell runs:
// the plates slide at the set speeds and the top plate falls under its weight.
#include "asperity/dem/scenario/shear_plates.hpp"

#include "asperity/dem/contact.hpp"
#include "asperity/dem/contact/damping/viscoelastic.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::dem::scenario;

TEST_CASE("the seed's cell") {
    std::mt19937_64 random(3);
    const ShearPlatesGeometry g;
    const auto [p, cell] = shear_plates_layout(g, random);
    CHECK(cell.lo == Vec3::Zero());
    CHECK(cell.hi.x() == doctest::Approx(30e-3).epsilon(1e-14));
    CHECK(cell.hi.y() == doctest::Approx(6e-3).epsilon(1e-14));
    CHECK(cell.area == doctest::Approx(1.8e-4).epsilon(1e-14));
    CHECK(cell.bottom_surface == doctest::Approx(1.5e-3).epsilon(1e-14));
    // Column: N pi/6 <d^3> / (f A) + d_max, <d^3> over d uniform in [1.14, 1.26] mm.
    const double a = 1.14e-3, b = 1.26e-3;
    const auto cube = [](double d) { return d * d * d; };
    const double mean_cube = (cube(a) + 4 * cube(0.5 * (a + b)) + cube(b)) / 6.0; // exact
    const double column = 800 * std::numbers::pi / 6 * mean_cube / (0.25 * 1.8e-4) + b;
    CHECK(cell.top_surface - cell.bottom_surface == doctest::Approx(column).epsilon(1e-12));

    std::map<int, int> members;
    std::size_t free = 0;
    double sum_d = 0.0;
    for (ParticleStore::Index i = 0; i < p.owned_count(); ++i) {
        const Vec3 x = p.position(i);
        if (!p.is_free(i)) {
            members[p.group(i)] += 1;
            CHECK(p.radius(i) == 0.75e-3);
            CHECK(p.type(i) == 1u);
            // centres on the grid ((i + 1/2) d_w, (j + 1/2) d_w)
            const double ix = x.x() / 1.5e-3 - 0.5, iy = x.y() / 1.5e-3 - 0.5;
            CHECK(std::abs(ix - std::round(ix)) < 1e-9);
            CHECK(std::abs(iy - std::round(iy)) < 1e-9);
            CHECK(ix > -0.5);
            CHECK(ix < 19.5);
            CHECK(iy < 3.5);
            const double z = p.group(i) == 0 ? 0.75e-3 : cell.top_surface + 0.75e-3;
            CHECK(x.z() == doctest::Approx(z).epsilon(1e-14));
        } else {
            ++free;
            sum_d += 2 * p.radius(i);
            CHECK(p.type(i) == 0u);
            CHECK(2 * p.radius(i) >= a);
            CHECK(2 * p.radius(i) <= b);
            CHECK(x.z() - p.radius(i) >= cell.bottom_surface);
            CHECK(x.z() + p.radius(i) <= cell.top_surface);
            CHECK(p.mass(i) == doctest::Approx(7900 * std::numbers::pi / 6 * cube(2 * p.radius(i)))
                                   .epsilon(1e-12));
        }
    }
    CHECK(members[0] == 80);
    CHECK(members[1] == 80);
    CHECK(free == 800);
    // mean diameter: sd of the mean 0.12 mm / sqrt(12 x 800) = 1.2 um
    CHECK(std::abs(sum_d / 800 - 1.2e-3) < 5e-6);
}

TEST_CASE("bad cells are refused with the parameter's name") {
    std::mt19937_64 random(1);
    const auto refused = [&](ShearPlatesGeometry g, const char* name) {
        CHECK_THROWS_WITH_AS((void)shear_plates_layout(g, random), doctest::Contains(name),
                             InvalidParameter);
    };
    ShearPlatesGeometry g;
    g.polydispersity = 0.5;
    refused(g, "polydispersity");
    g = {};
    g.particle_diameter = 0.6e-3; // falls through the 0.62 mm holes of the plates
    refused(g, "smallest free-particle diameter");
    g = {};
    g.wall_width = 1;
    refused(g, "wall_width");
    g = {};
    g.particles = 0;
    refused(g, "particles");
    g = {};
    g.particle_diameter = -1e-3;
    refused(g, "particle_diameter");
    g = {};
    g.fill_fraction = 0.6;
    refused(g, "fill_fraction");
}

TEST_CASE("the cell runs: plates slide, the top plate falls") {
    using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
    std::mt19937_64 random(5);
    ShearPlatesGeometry g;
    g.particles = 50;
    auto [store, cell] = shear_plates_layout(g, random);
    Model::params m;
    m.normal = Hertz::from_stiffness(3.44e6);
    m.damping = Viscoelastic::from_coefficient(12.0);
    m.tangential = HistorySpring::from_stiffness(434.0, 0.5);
    TypePairTable<Model::params> table(2);
    table.set(0, 0, m);
    table.set(0, 1, m);
    table.set(1, 1, m);
    SimulationConfig config;
    const double dt = 1.5e-6;
    config.time_step = dt;
    config.gravity = Vec3(0, 0, -9.81);
    config.time_step_check = TimeStepCheck::hertz_stiffness(store, 3.44e6, 0.5);
    auto sim = make_shear_plates<Model>(std::move(store), cell, table, config, 1e-4);
    CHECK(sim.wall<0>().members().size() == 80);
    CHECK(sim.wall<1>().members().size() == 80);
    start_shear(sim, 0.12, -0.02);
    const int steps = 100;
    sim.run(steps);
    const double t = sim.time();
    CHECK(t == doctest::Approx(steps * dt).epsilon(1e-12));
    CHECK(plate_displacement(sim) == doctest::Approx(0.14 * t).epsilon(1e-9));
    const ParticleStore& p = sim.particles();
    for (const auto i : sim.wall<1>().members())
        CHECK(p.velocity(i).x() == doctest::Approx(0.12).epsilon(1e-14));
    for (const auto i : sim.wall<0>().members()) {
        CHECK(p.velocity(i).x() == doctest::Approx(-0.02).epsilon(1e-14));
        CHECK(p.position(i).z() == 0.75e-3);
    }
    // No particle reaches the top plate in 0.15 ms: it falls freely (symplectic Euler).
    const double fall = -9.81 * dt * dt * steps * (steps + 1) / 2.0;
    CHECK(top_surface(sim, cell) - cell.top_surface == doctest::Approx(fall).epsilon(1e-9));
    CHECK(shear_stress(sim, cell) == 0.0);
    CHECK_THROWS_AS(start_shear(sim, 0.1, 0.1), InvalidParameter);
    CHECK_THROWS_AS((void)make_shear_plates<Model>(sim.particles(), cell, table, config, -1.0),
                    InvalidParameter);
}
