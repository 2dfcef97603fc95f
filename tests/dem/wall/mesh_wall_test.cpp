// Mesh wall: one contact per real touching point (face, convex edge, vertex), two in a concave
// corner, the same contact as the analytic plane on a flat mesh, and rigid motion.
#include "asperity/dem/contact.hpp"
#include "asperity/dem/contact/damping/viscoelastic.hpp"
#include "asperity/dem/contact/tangential/history_spring.hpp"
#include "asperity/dem/engine.hpp"
#include "asperity/dem/wall/mesh_wall.hpp"
#include "asperity/dem/wall/plane_wall.hpp"

#include <doctest/doctest.h>

#include <vector>

using namespace asperity;
using namespace asperity::dem;

static_assert(SurfaceWall<MeshWall>);
// A mesh does not bound its approach: the Simulation scans every particle for it each step.
static_assert(!BoundedApproachWall<MeshWall>);

namespace {
std::vector<WallContactPoint> contacts(const MeshWall& w, const Vec3& x, double reach) {
    std::vector<WallContactPoint> out;
    w.for_each_contact(x, reach, [&](const WallContactPoint& c) { out.push_back(c); });
    return out;
}
// A square [0, L]^2 in z = 0 split into n x n cells of two triangles each.
TriangleMesh floor_mesh(double L, int n) {
    TriangleMesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            m.vertices.push_back(Vec3(L * i / n, L * j / n, 0));
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
            m.triangles.push_back({a, b, c});
            m.triangles.push_back({a, c, d});
        }
    return m;
}
// Add a vertical wall x = 0 (the plane x = 0, 0 <= y, z <= L) as two triangles.
TriangleMesh with_side_wall(TriangleMesh m, double L) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    for (const Vec3& v : {Vec3(0, 0, 0), Vec3(0, L, 0), Vec3(0, L, L), Vec3(0, 0, L)})
        m.vertices.push_back(v);
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
    return m;
}
} // namespace

TEST_CASE("a flat mesh gives exactly the plane-wall contact, on faces, edges and vertices") {
    const double L = 0.01, r = 0.6e-3;
    const MeshWall mesh(floor_mesh(L, 4), 1);
    const PlaneWall plane(Vec3::Zero(), Vec3::UnitZ(), 1);
    // Over a face, over a shared diagonal, over a shared grid edge, over a vertex of 6 triangles.
    for (const Vec3& x : {Vec3(3.3e-3, 1.1e-3, 0.5e-3), Vec3(1.25e-3, 1.25e-3, 0.5e-3),
                          Vec3(2.5e-3, 1.0e-3, 0.5e-3), Vec3(5e-3, 5e-3, 0.55e-3)}) {
        const auto c = contacts(mesh, x, r);
        REQUIRE(c.size() == 1);
        std::vector<WallContactPoint> p;
        plane.for_each_contact(x, r, [&](const WallContactPoint& q) { p.push_back(q); });
        CHECK((c[0].point - p[0].point).norm() < 1e-15);
    }
    CHECK(contacts(mesh, Vec3(5e-3, 5e-3, 0.7e-3), r).empty());
    // Seen from below, the shell is a wall as well.
    CHECK(contacts(mesh, Vec3(5e-3, 5e-3, -0.5e-3), r).size() == 1);
}

TEST_CASE("convex edge: one contact at the edge; concave corner: two face contacts") {
    const double L = 0.01, r = 0.6e-3;
    const MeshWall mesh(with_side_wall(floor_mesh(L, 2), L), 0);
    // Concave corner between the floor z = 0 and the side wall x = 0.
    const auto corner = contacts(mesh, Vec3(0.5e-3, 4e-3, 0.5e-3), r);
    REQUIRE(corner.size() == 2);
    // The outer edge of the floor at x = L: a sphere beyond it touches the edge only.
    const auto edge = contacts(mesh, Vec3(L + 0.3e-3, 3e-3, 0.3e-3), r);
    REQUIRE(edge.size() == 1);
    CHECK(edge[0].point.isApprox(Vec3(L, 3e-3, 0)));
}

TEST_CASE("rigid motion: translated, rotated, with the wall velocity at the contact") {
    const double L = 0.01, r = 0.6e-3;
    const Vec3 omega(0, 0, 3.0), v(0, 0, 0.2);
    MeshWall mesh(floor_mesh(L, 2), 0, Vec3(-5e-3, -5e-3, 0), Quat::Identity(), v, omega);
    mesh.move_to(0.01);
    // Rotation about z keeps the floor in its plane (now at z = 2 mm) and spins it.
    const Vec3 x(2e-3, 1e-3, 2e-3 + 0.5e-3);
    const auto c = contacts(mesh, x, r);
    REQUIRE(c.size() == 1);
    CHECK(c[0].point.isApprox(Vec3(2e-3, 1e-3, 2e-3)));
    const Vec3 arm = c[0].point - mesh.position();
    CHECK(c[0].velocity.isApprox(v + omega.cross(arm)));
    CHECK(mesh.orientation().isApprox(Quat(Eigen::AngleAxisd(0.03, Vec3::UnitZ()))));
    CHECK_THROWS_AS(MeshWall(TriangleMesh{}, 0), InvalidParameter);
}

TEST_CASE("in a Simulation, an oblique bounce on a flat mesh equals the bounce on a plane") {
    using Model = Contact<Hertz, Viscoelastic, HistorySpring>;
    Model::params p;
    p.normal = Hertz::from_modulus(1e8);
    p.damping = Viscoelastic::from_coefficient(2.0);
    p.tangential = HistorySpring::from_stiffness(300.0, 0.3);
    TypePairTable<Model::params> t(2);
    t.set(0, 0, p);
    t.set(0, 1, p);
    t.set(1, 1, p);
    SimulationConfig c;
    c.time_step = 1e-6;
    c.gravity = Vec3(0, 0, -9.81);
    c.time_step_check.override_check = true; // t_c ~ 45 us
    auto sphere = [] {
        ParticleStore s;
        ParticleSpec a;
        a.radius = 0.5e-3;
        a.density = 2500;
        a.position = Vec3(3.3e-3, 4.1e-3, 0.6e-3);
        a.velocity = Vec3(0.2, 0.1, -0.3);
        s.add(a);
        return s;
    };
    Simulation<Model, AllPairs, VelocityVerlet<>, Open, PlaneWall> on_plane(
        sphere(), t, c, Open{}, AllPairs{}, PlaneWall(Vec3::Zero(), Vec3::UnitZ(), 1));
    Simulation<Model, AllPairs, VelocityVerlet<>, Open, MeshWall> on_mesh(
        sphere(), t, c, Open{}, AllPairs{}, MeshWall(floor_mesh(0.01, 4), 1));
    on_plane.run(600);
    on_mesh.run(600);
    const ParticleStore &a = on_plane.particles(), &b = on_mesh.particles();
    REQUIRE(a.velocity(0).z() > 0.0); // bounced; friction changed v_x and the spin
    CHECK(a.angular_velocity(0).norm() > 1.0);
    // Same law and geometry; the mesh's contact point differs from the plane's in the last bit.
    CHECK((a.position(0) - b.position(0)).norm() < 1e-12);
    CHECK((a.velocity(0) - b.velocity(0)).norm() < 1e-9 * a.velocity(0).norm());
    CHECK((a.angular_velocity(0) - b.angular_velocity(0)).norm() <
          1e-9 * a.angular_velocity(0).norm());
}
