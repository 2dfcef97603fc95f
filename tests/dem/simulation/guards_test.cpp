// The engine's physics guards (detail/guards.hpp) against hand-computed thresholds: a particle
// leaving the box on an axis that is not periodic stops the run within the rebuild interval of
// its crossing, or is removed and counted; a periodic axis or a boundary without a box loses
// nothing; a displacement per step |v| dt just above the skin stops the run and one just below
// does not; an angular velocity whose kinetic energy overflows stops it; a start with an overlap
// above warn_overlap_fraction is reported with the pair and its position, one just below is not.
#include "asperity/dem/simulation/simulation.hpp"

#include "../support/engine_fixtures.hpp"

#include <doctest/doctest.h>

#include <sstream>
#include <string>

using namespace asperity;
using namespace asperity::dem;

namespace {

constexpr double radius = 0.5e-3; // [m]
constexpr double dt = 1e-6;       // [s]
constexpr double skin = 1e-4;     // [m]

SimulationConfig config(std::ostream* warnings = nullptr) {
    SimulationConfig c;
    c.time_step = dt;
    c.time_step_check = TimeStepCheck::overridden();
    c.sort_interval = 0;
    c.warnings = warnings;
    return c;
}

ParticleStore spheres(std::initializer_list<std::pair<Vec3, Vec3>> at_velocity) {
    ParticleStore p;
    for (const auto& [x, v] : at_velocity)
        p.add({.radius = radius, .density = 7900.0, .position = x, .velocity = v});
    return p;
}

template <class B>
auto make(ParticleStore p, const B& boundary, const SimulationConfig& c = config()) {
    return Simulation<test::SteelModel, VerletList, VelocityVerlet<>, B>(
        std::move(p), TypePairTable<test::SteelModel::params>::uniform(test::steel_params()), c,
        boundary, VerletList(skin));
}

const Vec3 centre(5e-3, 5e-3, 5e-3);
const Vec3 hi(1e-2, 1e-2, 1e-2);

std::string unstable_message(auto& sim, std::size_t steps) {
    try {
        sim.run(steps);
    } catch (const SimulationUnstable& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST_CASE("a particle leaving a closed axis stops the run at the first rebuild after it left") {
    const double speed = 10.0; // [m/s]: 1e-5 m per step, a rebuild every 6 steps (skin / 2)
    auto sim = make(spheres({{centre, Vec3(speed, 0, 0)}, {Vec3(2e-3, 2e-3, 2e-3), Vec3::Zero()}}),
                    Open(Vec3::Zero(), hi));
    // It crosses x = 1e-2 m after (1e-2 - 5e-3) / 10 = 500 steps, and is seen at the next
    // rebuild, at most skin / 2 / (v dt) + 1 = 6 steps later.
    const std::string m = unstable_message(sim, 1000);
    CAPTURE(m);
    CHECK(m.find("lost particle") != std::string::npos);
    CHECK(m.find("particle id 0 at x = (0.01") != std::string::npos);
    CHECK(m.find("on axis x") != std::string::npos);
    CHECK(sim.step_count() > 500);
    CHECK(sim.step_count() <= 507);
    CHECK(sim.particles().position(*sim.particles().index_of(0)).x() > hi.x());
    CHECK(sim.particles().position(*sim.particles().index_of(0)).x() < hi.x() + 0.5 * skin + 2e-5);
}

TEST_CASE("with LostParticles::remove the particle is deleted and counted, the others stay") {
    SimulationConfig c = config();
    c.lost_particles = LostParticles::remove;
    auto sim = make(spheres({{centre, Vec3(0, 0, -10.0)}, {Vec3(2e-3, 2e-3, 2e-3), Vec3::Zero()}}),
                    Open(Vec3::Zero(), hi), c);
    sim.run(490); // 4.9e-3 m down: still inside
    CHECK(sim.lost_count() == 0);
    CHECK(sim.particles().owned_count() == 2);
    sim.run(20); // crosses z = 0 at step 500
    CHECK(sim.lost_count() == 1);
    REQUIRE(sim.particles().owned_count() == 1);
    CHECK(sim.particles().id(0) == 1);
    sim.run(10); // and the run goes on without it
    CHECK(sim.particles().owned_count() == 1);
}

TEST_CASE("a periodic axis and a boundary without a box lose nothing") {
    auto periodic =
        make(spheres({{centre, Vec3(10.0, 0, 0)}}), Periodic<Axis::x>(Vec3::Zero(), hi));
    periodic.run(1000); // 1e-2 m: once around
    CHECK(periodic.particles().position(0).x() >= 0.0);
    CHECK(periodic.particles().position(0).x() < hi.x());
    auto open = make(spheres({{centre, Vec3(10.0, 0, 0)}}), Open{});
    open.run(1000);
    CHECK(open.particles().position(0).x() > hi.x());
    CHECK(open.lost_count() == 0);
}

TEST_CASE("a start with a particle outside the box is refused, naming it") {
    auto outside = [] {
        (void)make(spheres({{centre, Vec3::Zero()}, {Vec3(5e-3, 5e-3, 1.2e-2), Vec3::Zero()}}),
                   Open(Vec3::Zero(), hi));
    };
    CHECK_THROWS_WITH_AS(outside(), doctest::Contains("start position z of particle id 1"),
                         InvalidParameter);
}

TEST_CASE("a displacement per step above the skin stops the run, one just below does not") {
    // |v| dt against the skin, 1 % either side.
    auto below = make(spheres({{centre, Vec3(0, 0.99 * skin / dt, 0)}}), Open{});
    CHECK(unstable_message(below, 3).empty());
    auto above = make(spheres({{centre, Vec3(0, 1.01 * skin / dt, 0)}}), Open{});
    const std::string m = unstable_message(above, 3);
    CAPTURE(m);
    CHECK(m.find("displacement per step of particle id 0") != std::string::npos);
    CHECK(above.step_count() == 1);
    // The case: 1e10 m/s.
    auto fast = make(spheres({{centre, Vec3(1e10, 0, 0)}}), Open{});
    CHECK(unstable_message(fast, 1).find("displacement per step") != std::string::npos);
}

TEST_CASE("an angular velocity whose kinetic energy overflows stops the run") {
    ParticleStore p = spheres({{centre, Vec3::Zero()}});
    p.angular_velocity(0) = Vec3(1e300, 0, 0); // I omega^2 / 2 = inf, omega itself finite
    auto spinning = make(std::move(p), Open{});
    const std::string m = unstable_message(spinning, 1);
    CAPTURE(m);
    CHECK(m.find("non-finite kinetic energy of particle id 0") != std::string::npos);
    ParticleStore q = spheres({{centre, Vec3::Zero()}});
    q.angular_velocity(0) = Vec3(1e150, 0, 0); // I omega^2 / 2 ~ 1e286 J: finite, no guard
    auto fast_but_finite = make(std::move(q), Open{});
    CHECK(unstable_message(fast_but_finite, 1).empty());
}

TEST_CASE("an initial overlap above warn_overlap_fraction is reported with the pair and where") {
    // Centre distance 2R - ratio R: overlap / R = ratio.
    const auto warning = [](double ratio) {
        std::ostringstream out;
        const Vec3 second = centre + Vec3((2.0 - ratio) * radius, 0, 0);
        (void)make(spheres({{centre, Vec3::Zero()}, {second, Vec3::Zero()}}), Open{}, config(&out));
        return out.str();
    };
    const std::string above = warning(0.0505);
    CAPTURE(above);
    CHECK(above.find("initial overlap / radius 0.0505 > warn_overlap_fraction 0.05") !=
          std::string::npos);
    CHECK(above.find("particle id 0 and particle id 1") != std::string::npos);
    CHECK(above.find("at x = (0.005, 0.005, 0.005) m") != std::string::npos);
    CHECK(warning(0.0495).empty());
    SimulationConfig c = config();
    c.warn_overlap_fraction = 0.3; // above max_overlap_fraction 0.25
    CHECK_THROWS_AS(make(spheres({{centre, Vec3::Zero()}}), Open{}, c), InvalidParameter);
}
