#include "asperity/dem/history/wall_contact_history.hpp"

#include "asperity/dem/contact.hpp"
#include "asperity/dem/contact/damping/viscoelastic.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"
#include "asperity/dem/engine.hpp"
#include "asperity/dem/wall/mesh_wall.hpp"
#include "asperity/dem/wall/plane_wall.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace asperity;
using namespace asperity::dem;

namespace {
struct S {
    double s = 0.0;
};

ParticleStore spheres_in_a_row(int count) {
    ParticleStore p;
    for (int n = 0; n < count; ++n) {
        ParticleSpec a;
        a.radius = 1e-3;
        a.density = 1000;
        a.position = Vec3(0.01 * n, 0, 0);
        p.add(a);
    }
    return p;
}
} // namespace

TEST_CASE("a committing step keeps exactly what it committed") {
    WallContactHistory<S> h;
    const WallContactKey a{7, 0, 0}, b{7, 1, 0}, c{7, 0, 3};
    CHECK(h.reader(0, 0).get(3, 0).s == 0.0); // a new contact starts from the default state
    h.commit(a, 3, {1.5});
    h.commit(c, 3, {3.5});
    // d (particle 5) was released: not committed
    h.commit(b, 3, {2.5});
    CHECK(h.size() == 0); // nothing changes before the step ends
    h.finish_step();
    CHECK(h.size() == 3);
    auto wall0 = h.reader(0, 0);
    CHECK(wall0.get(3, 3).s == 3.5); // several contacts of one particle, in any order
    CHECK(wall0.get(3, 0).s == 1.5);
    CHECK(wall0.get(5, 0).s == 0.0);
    CHECK(h.reader(1, 0).get(3, 0).s == 2.5);
    CHECK(h.reader(2, 0).get(3, 0).s == 0.0); // a wall with no contacts

    h.commit(a, 3, {1.7}); // b's and c's points left the walls' reach: not reported
    h.finish_step();
    CHECK(h.size() == 1);
    CHECK(h.reader(0, 0).get(3, 0).s == 1.7);
    CHECK(h.reader(0, 0).get(3, 3).s == 0.0); // a later contact starts from an empty spring
    CHECK(h.reader(1, 0).get(3, 0).s == 0.0);
    h.finish_step(); // nothing committed: all gone
    CHECK(h.size() == 0);
}

TEST_CASE("a reader walks forward from its first index") {
    WallContactHistory<S> h;
    for (const ParticleStore::Index i : {1u, 4u, 9u})
        h.commit({i, 0, 0}, i, {double(i)});
    h.finish_step();
    auto all = h.reader(0, 0);
    CHECK(all.get(0, 0).s == 0.0);
    CHECK(all.get(1, 0).s == 1.0);
    CHECK(all.get(5, 0).s == 0.0);
    CHECK(all.get(9, 0).s == 9.0);
    CHECK(all.get(10, 0).s == 0.0);
    auto from_two = h.reader(0, 2); // a part that starts at index 2
    CHECK(from_two.get(4, 0).s == 4.0);
    CHECK(from_two.get(9, 0).s == 9.0);
}

TEST_CASE("after a re-sort or a removal the entries follow their particles by id") {
    ParticleStore p = spheres_in_a_row(4);
    WallContactHistory<S> h;
    h.follow(p);
    for (ParticleStore::Index i = 0; i < 4; ++i)
        h.commit({p.id(i), 0, 0}, i, {10.0 + double(p.id(i))});
    h.finish_step();
    const std::vector<ParticleStore::Index> reversed{3, 2, 1, 0};
    p.reorder(reversed);
    h.follow(p);
    auto r = h.reader(0, 0);
    for (ParticleStore::Index i = 0; i < 4; ++i)
        CHECK(r.get(i, 0).s == 10.0 + double(p.id(i)));
    const ParticleStore::Id gone = p.id(1);
    p.remove_if([](ParticleStore::Index i) { return i == 1; });
    h.follow(p);
    CHECK(h.size() == 3);
    auto after = h.reader(0, 0);
    for (ParticleStore::Index i = 0; i < 3; ++i) {
        CHECK(p.id(i) != gone);
        CHECK(after.get(i, 0).s == 10.0 + double(p.id(i)));
    }
}

TEST_CASE("a restored history is indexed for the store it is restored into") {
    ParticleStore p = spheres_in_a_row(3);
    const std::vector<ParticleStore::Index> order{2, 0, 1};
    p.reorder(order);
    WallContactHistory<S> h;
    h.restore({{{p.id(0), 1, 0}, {5.0}}, {{p.id(2), 1, 4}, {6.0}}, {{99, 1, 0}, {7.0}}}, p);
    CHECK(h.size() == 2); // particle id 99 does not exist
    auto r = h.reader(1, 0);
    CHECK(r.get(0, 0).s == 5.0);
    CHECK(r.get(2, 4).s == 6.0);
}

namespace {
using Sliding = Contact<Hertz, Viscoelastic, HistorySpring>;

Sliding::params sliding_params() {
    Sliding::params p;
    p.normal = Hertz::from_modulus(1e8);
    p.damping = Viscoelastic::from_coefficient(2.0);
    p.tangential = HistorySpring::from_stiffness(300.0, 0.3);
    return p;
}

// One sphere (R = 0.5 mm, wall of the same type) pressed 2 um into the wall z = 0, sliding along x
// at 0.1 m/s.
ParticleStore sliding_sphere() {
    ParticleStore s;
    ParticleSpec a;
    a.radius = 0.5e-3;
    a.density = 2500;
    a.position = Vec3(3.3e-3, 1.1e-3, 0.5e-3 - 2e-6);
    a.velocity = Vec3(0.1, 0.0, 0.0);
    s.add(a);
    return s;
}

template <class W>
Simulation<Sliding, AllPairs, VelocityVerlet<>, Open, W> sliding_on(ParticleStore s, W wall) {
    SimulationConfig c;
    c.time_step = 1e-6;
    c.gravity = Vec3(0, 0, -9.81);
    c.time_step_check.override_check = true; // t_c ~ 45 us at 0.1 m/s: dt = t_c / 45
    return {std::move(s),
            TypePairTable<Sliding::params>::uniform(sliding_params()),
            c,
            Open{},
            AllPairs{},
            std::move(wall)};
}

// The wall stops reporting a contact point that leaves its reach; the history of that
// contact must not survive until the particle touches the wall again.
template <class W>
void check_spring_restarts_after_leaving_reach(const W& wall) {
    auto sim = sliding_on(sliding_sphere(), wall);
    sim.run(20);
    REQUIRE(sim.wall_history().size() == 1);
    const Vec3 loaded = sim.particles().force(0);
    REQUIRE(std::abs(loaded.x()) > 1e-4); // the spring holds ~ k_t v t = 6e-4 N
    const Vec3 x = sim.particles().position(0), v = sim.particles().velocity(0);
    const Vec3 w = sim.particles().angular_velocity(0);

    sim.particles().position(0).z() = 5e-3; // lifted far out of reach within one step
    sim.refresh_forces();
    sim.step();
    CHECK(sim.wall_history().size() == 0);

    sim.particles().position(0) = x; // put back where and as it was
    sim.particles().velocity(0) = v;
    sim.particles().angular_velocity(0) = w;
    sim.refresh_forces();
    sim.step();

    ParticleStore same = sliding_sphere();
    same.position(0) = x;
    same.velocity(0) = v;
    same.angular_velocity(0) = w;
    auto fresh = sliding_on(std::move(same), wall); // a first contact: empty spring
    fresh.step();
    CHECK(sim.particles().force(0) == fresh.particles().force(0));
    CHECK(sim.particles().velocity(0) == fresh.particles().velocity(0));
    CHECK(std::abs(sim.particles().force(0).x()) < 0.1 * std::abs(loaded.x()));
}
} // namespace

TEST_CASE("a plane-wall contact that left reach restarts with an empty spring") {
    check_spring_restarts_after_leaving_reach(PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 0));
}

TEST_CASE("a mesh-wall contact that left reach restarts with an empty spring") {
    TriangleMesh square; // [0, 1 cm]^2 in z = 0
    square.vertices = {Vec3(0, 0, 0), Vec3(0.01, 0, 0), Vec3(0.01, 0.01, 0), Vec3(0, 0.01, 0)};
    square.triangles = {{0, 1, 2}, {0, 2, 3}};
    check_spring_restarts_after_leaving_reach(MeshWall(square, 0));
}
