// The viscosity observable on a prescribed linear shear: free particles on a lattice between
// two plates with v_x = gamma_dot (z - z0) + v0 set by hand (plus v_y, v_z that must not
// matter), wall particles and free particles outside the gap that must be ignored. The binned
// profile and the instantaneous shear rate recover gamma_dot exactly, R^2 = 1, and a known
// stress over that rate gives eta = tau / gamma_dot; a curved profile has R^2 < 1 equal to an
// independent fit of the bin means written here.
#include "asperity/dem/observe/velocity_profile.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace asperity;
using namespace asperity::dem;
using namespace asperity::dem::observe;

namespace {
constexpr double z_bottom = 1.5e-3, z_top = 9.1e-3, gamma_dot = 17.3, v0 = -0.04;

ParticleStore sheared_bed(double curvature) {
    ParticleStore p;
    for (int i = 0; i < 6; ++i)
        for (int k = 0; k < 30; ++k) {
            ParticleSpec s;
            s.radius = 0.6e-3;
            s.density = 7900.0;
            const double z = z_bottom + (k + 0.37) * (z_top - z_bottom) / 30.0;
            s.position = Vec3(1e-3 * i, 0.3e-3 * k, z);
            const double u = z - z_bottom;
            s.velocity = Vec3(gamma_dot * u + v0 + curvature * u * u, 0.3 * (i - 2), -0.1 * k);
            p.add(s);
        }
    ParticleSpec wall; // inside the gap, but not free: ignored
    wall.radius = 0.75e-3;
    wall.density = 7900.0;
    wall.position = Vec3(0, 0, 5e-3);
    wall.velocity = Vec3(40.0, 0, 0);
    wall.motion = Motion::prescribed;
    wall.group = 0;
    p.add(wall);
    ParticleSpec outside; // free but above the top plate's surface: ignored
    outside.radius = 0.6e-3;
    outside.density = 7900.0;
    outside.position = Vec3(0, 0, z_top + 1e-4);
    outside.velocity = Vec3(-30.0, 0, 0);
    p.add(outside);
    return p;
}
} // namespace

TEST_CASE("a prescribed linear shear gives the shear rate exactly") {
    const ParticleStore p = sheared_bed(0.0);
    VelocityProfile profile(7); // bins not aligned with the lattice rows
    profile.sample(p, z_bottom, z_top);
    profile.sample(p, z_bottom, z_top);
    CHECK(profile.configurations() == 2);
    std::size_t counted = 0;
    for (const auto& b : profile.bins()) {
        CHECK(b.samples > 0);
        CHECK(b.v_x == doctest::Approx(gamma_dot * (b.z - z_bottom) + v0).epsilon(1e-12));
        counted += b.samples;
    }
    CHECK(counted == 2 * 180);
    const LineFit fit = profile.fit();
    CHECK(fit.slope == doctest::Approx(gamma_dot).epsilon(1e-12));
    CHECK(fit.r_squared == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(shear_rate(p, z_bottom, z_top) == doctest::Approx(gamma_dot).epsilon(1e-12));
}

TEST_CASE("viscosity of a known stress over the prescribed shear") {
    // The top plate (30 mm x 6 mm) feels F_x = -0.0216 N from the bed: tau = 0.0216 / 1.8e-4
    // = 120 Pa; eta = 120 / 17.3 Pa s.
    const double area = 30e-3 * 6e-3;
    const double tau = plate_shear_stress(Vec3(-0.0216, 0.5, -3.0), area);
    CHECK(tau == doctest::Approx(120.0).epsilon(1e-13));
    const ParticleStore p = sheared_bed(0.0);
    std::vector<double> stress, rate;
    for (int s = 0; s < 40; ++s) {
        stress.push_back(tau + (s % 2 ? 1.0 : -1.0)); // noise that averages out in each block
        rate.push_back(shear_rate(p, z_bottom, z_top));
    }
    const Viscosity eta = effective_viscosity(steady_window(stress), steady_window(rate));
    CHECK(eta.stress == doctest::Approx(120.0).epsilon(1e-13));
    CHECK(eta.shear_rate == doctest::Approx(gamma_dot).epsilon(1e-12));
    CHECK(eta.viscosity == doctest::Approx(120.0 / gamma_dot).epsilon(1e-12));
    CHECK(eta.viscosity_error == doctest::Approx(0.0).epsilon(1e-9));
    // Error propagation by hand: 10 +- 1 Pa over 5 +- 0.5 /s: 2 sqrt(0.1^2 + 0.1^2) Pa s.
    SteadyWindow s, r;
    s.mean = 10.0;
    s.mean_error = 1.0;
    r.mean = 5.0;
    r.mean_error = 0.5;
    const Viscosity e = effective_viscosity(s, r);
    CHECK(e.viscosity == doctest::Approx(2.0).epsilon(1e-14));
    CHECK(e.viscosity_error == doctest::Approx(2.0 * std::sqrt(0.02)).epsilon(1e-14));
    r.mean = 0.0;
    CHECK_THROWS_AS((void)effective_viscosity(s, r), InvalidParameter);
}

TEST_CASE("a curved profile is less linear") {
    const ParticleStore p = sheared_bed(-2000.0);
    VelocityProfile profile(5);
    profile.sample(p, z_bottom, z_top);
    // Independent: the bins' mean z and v_x from the lattice, then R^2 of their line.
    std::vector<double> sz(5, 0.0), sv(5, 0.0), n(5, 0.0);
    for (int k = 0; k < 30; ++k) {
        const double u = (k + 0.37) * (z_top - z_bottom) / 30.0;
        const int b = static_cast<int>(5.0 * u / (z_top - z_bottom));
        sz[b] += 6 * (z_bottom + u);
        sv[b] += 6 * (gamma_dot * u + v0 - 2000.0 * u * u);
        n[b] += 6;
    }
    double mz = 0, mv = 0;
    for (int b = 0; b < 5; ++b) {
        sz[b] /= n[b];
        sv[b] /= n[b];
        mz += sz[b] / 5;
        mv += sv[b] / 5;
    }
    double sxx = 0, sxy = 0, syy = 0;
    for (int b = 0; b < 5; ++b) {
        sxx += (sz[b] - mz) * (sz[b] - mz);
        sxy += (sz[b] - mz) * (sv[b] - mv);
        syy += (sv[b] - mv) * (sv[b] - mv);
    }
    const LineFit fit = profile.fit();
    CHECK(fit.slope == doctest::Approx(sxy / sxx).epsilon(1e-12));
    CHECK(fit.r_squared == doctest::Approx(sxy * sxy / (sxx * syy)).epsilon(1e-12));
    CHECK(fit.r_squared < 0.99);
}

TEST_CASE("velocity profile checkpoint state and refusals") {
    const ParticleStore p = sheared_bed(0.0);
    VelocityProfile a(4), b(4);
    a.sample(p, z_bottom, z_top);
    b.restore(a.state());
    CHECK(b.state() == a.state());
    CHECK(b.fit().slope == a.fit().slope);
    VelocityProfile c(5);
    CHECK_THROWS_AS(c.restore(a.state()), InvalidParameter);
    CHECK_THROWS_WITH_AS(VelocityProfile(1), doctest::Contains("bins"), InvalidParameter);
    CHECK_THROWS_WITH_AS(a.sample(p, z_top, z_bottom), doctest::Contains("gap"), InvalidParameter);
    CHECK_THROWS_AS((void)plate_shear_stress(Vec3::Zero(), 0.0), InvalidParameter);
}
