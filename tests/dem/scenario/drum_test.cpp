// The drum scenario: the ring of wall particles sits at radius (D + d_w) / 2 with the spacing,
// rows and stagger computed here by hand; bad setups are refused naming the parameter; a small
// drum fills, settles below 1e-6 and its Froude number is R omega^2 / g.
#include "asperity/dem/contact.hpp"
#include "asperity/dem/contact/damping/viscoelastic.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"
#include "asperity/dem/scenario/drum.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::dem::scenario;

TEST_CASE("the seed's ring: 3 staggered rows of touching 1.5 mm particles on (D + d_w) / 2") {
    const DrumRingGeometry g{0.06, 1.5e-3, 3.6e-3};
    const auto l = drum_ring_layout(g);
    CHECK(l.ring_radius == doctest::Approx(0.03075));
    CHECK(l.rows == 3);
    CHECK(l.row_pitch == doctest::Approx(1.2e-3));
    // by hand: pi / asin(0.75 / 30.75) = 128.79 -> 128 per row, chord 1.5093 mm >= 1.5 mm
    CHECK(l.per_row == 128);
    const auto sites = drum_ring_sites(g);
    REQUIRE(sites.size() == 3 * 128);
    for (const auto& s : sites) {
        CHECK(std::hypot(s.position.x(), s.position.z()) == doctest::Approx(0.03075));
        CHECK(s.radius == 0.75e-3);
    }
    const double chord = (sites[1].position - sites[0].position).norm();
    CHECK(chord == doctest::Approx(2 * 0.03075 * std::sin(std::numbers::pi / 128)));
    CHECK(chord >= 1.5e-3);
    // closed: the last of a row is one spacing from the first
    CHECK((sites[127].position - sites[0].position).norm() == doctest::Approx(chord));
    // rows at y = 0.6, 1.8, 3.0 mm; the middle one turned by half a spacing
    CHECK(sites[0].position.y() == doctest::Approx(0.6e-3));
    CHECK(sites[128].position.y() == doctest::Approx(1.8e-3));
    CHECK(sites[256].position.y() == doctest::Approx(3.0e-3));
    CHECK(std::atan2(sites[128].position.z(), sites[128].position.x()) ==
          doctest::Approx(std::numbers::pi / 128));
    CHECK(std::atan2(sites[256].position.z(), sites[256].position.x()) == doctest::Approx(0.0));
}

TEST_CASE("bad setups are refused with the parameter") {
    const auto refused = [](DrumSetup s, const std::string& name) {
        try {
            validate(s);
        } catch (const InvalidParameter& e) {
            CHECK(e.name() == name);
            return;
        }
        FAIL("accepted a bad " << name);
    };
    DrumSetup s;
    s.rpm = 0;
    refused(s, "rpm");
    s = {};
    s.inner_diameter = 4e-3;
    refused(s, "inner_diameter");
    s = {};
    s.particle_diameter = -1e-3;
    refused(s, "particle_diameter");
    s = {};
    s.fill = 1.2;
    refused(s, "fill");
    s = {};
    s.particles = 40000; // more than the drum holds
    refused(s, "particles");
    s = {};
    CHECK_NOTHROW(validate(s));
}

TEST_CASE("Froude number R omega^2 / g") {
    DrumSetup s;
    s.inner_diameter = 0.0802;
    s.rpm = 1.05;
    const double w = 1.05 * 2 * std::numbers::pi / 60;
    CHECK(froude(s) == doctest::Approx(0.0401 * w * w / 9.81));
    CHECK(froude(s) == doctest::Approx(4.94e-5).epsilon(0.01)); // the seed's ch. 2 value
}

TEST_CASE("a small drum fills by level (a quarter), settles below 1e-6 and keeps its ring") {
    using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
    DrumSetup s;
    s.inner_diameter = 12e-3;
    s.particles = 60;
    s.fill = 0.25;
    TypePairTable<Model::params> table(2);
    Model::params p;
    p.normal = Hertz::from_stiffness(3.44e5);
    p.damping = Viscoelastic::from_coefficient(3.8);
    p.tangential = HistorySpring::from_stiffness(43.4, 0.3);
    table.set(0, 0, p);
    table.set(0, 1, p);
    table.set(1, 1, p);
    SimulationConfig c;
    c.time_step = 5e-6;
    c.gravity = Vec3(0, 0, -9.81);
    c.time_step_check.override_check = true;
    SettleCriterion criterion;
    criterion.check_every = 500;
    std::mt19937_64 random(2);
    const DrumFill f = fill_drum<Model>(s, table, c, criterion, random);
    CHECK(f.first.settled);
    REQUIRE(f.second);
    CHECK(f.second->settled);
    CHECK(f.second->ratio < 1e-6);
    CHECK(f.removed > 0);
    std::size_t walls = 0, free = 0;
    for (ParticleStore::Index i = 0; i < f.particles.owned_count(); ++i) {
        if (f.particles.is_free(i)) {
            ++free;
            CHECK(f.particles.position(i).z() <= -6e-3 + 0.25 * 12e-3);
        } else {
            ++walls;
        }
    }
    CHECK(walls == drum_ring_sites(ring_geometry(s)).size());
    CHECK(free + f.removed == 60);
    // the rotating drum turns the ring rigidly by omega t
    auto drum = make_drum<Model>(f.particles, s, table, c, angular_speed(s.rpm));
    const Vec3 before = drum.particles().position(0);
    drum.run(1000);
    const double turned =
        std::atan2(drum.particles().position(0).z(), drum.particles().position(0).x()) -
        std::atan2(before.z(), before.x());
    CHECK(std::abs(turned) == doctest::Approx(angular_speed(10) * 1000 * 5e-6).epsilon(1e-3));
}
