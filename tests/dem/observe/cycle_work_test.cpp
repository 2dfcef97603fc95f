// The loop-area quadrature of cycle_work.hpp against analytic loops. A Kelvin-Voigt drive
// F = k x + c xdot with x = X sin(w t) traces an ellipse of area pi c w X^2; N samples per period
// at equal phase steps are a linear image of the regular N-gon inscribed in the unit circle, so
// the trapezoid (shoelace) sum is exactly pi c w X^2 sin(2 pi / N) / (2 pi / N). A pure spring
// (c = 0) encloses no area. A 1 % change of c moves every area by 1 %: the tolerances below are
// far tighter.
#include "asperity/dem/observe/cycle_work.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace asperity::dem::observe;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double k = 2.0e4, c = 3.0, f = 700.0, w = 2.0 * pi * f, X = 5e-5, T = 1.0 / f;
double polygon_factor(int n) {
    const double h = 2.0 * pi / n;
    return std::sin(h) / h;
}
} // namespace

TEST_CASE("loop_work of an ellipse sampled at N points: the inscribed polygon's area") {
    for (int n : {8, 100, 1000}) {
        std::vector<double> x, F;
        for (int i = 0; i <= n; ++i) {
            const double t = T * i / n;
            x.push_back(X * std::sin(w * t));
            F.push_back(k * x.back() + c * X * w * std::cos(w * t));
        }
        const double exact = pi * c * w * X * X;
        CHECK(loop_work(x, F) == doctest::Approx(exact * polygon_factor(n)).epsilon(1e-12));
        if (n == 1000)
            CHECK(std::abs(loop_work(x, F) / exact - 1.0) < 1e-5);
    }
    const std::vector<double> a{0.0, 1.0}, b{1.0};
    CHECK_THROWS((void)loop_work(a, b));
}

TEST_CASE("a pure spring gives zero work per cycle; a damper pi c w X^2, with split cycles") {
    // dt does not divide T and the run starts off a boundary: every cycle is cut between samples.
    const double dt = T / 997.3;
    CycleWork spring(T, 1), damper(T, 1);
    for (double t = 0.3 * dt; t < 5.2 * T; t += dt) {
        const double x = X * std::sin(w * t), v = X * w * std::cos(w * t);
        spring.add(t, x, k * x);
        damper.add(t, x, k * x + c * v);
    }
    REQUIRE(spring.completed() == 5);
    REQUIRE(damper.cycles().size() == 4);
    const double exact = pi * c * w * X * X;
    for (double e : spring.cycles())
        CHECK(std::abs(e) < 1e-4 * exact);
    for (double e : damper.cycles())
        CHECK(std::abs(e / exact - 1.0) < 2e-5); // O((2 pi / 997)^2 / 6) = 7e-6
    CHECK(std::abs(damper.mean() / exact - 1.0) < 2e-5);
    CHECK(damper.spread() < 1e-5 * exact);
}

TEST_CASE("mean and spread of the kept cycles, worked by hand") {
    // x = X (1 - cos w t): xdot = 0 at every boundary, so a damping constant that changes
    // from cycle to cycle (c_j = c (1 + 0.1 j)) keeps F continuous. Work of cycle j:
    // pi c_j w X^2 (times the polygon factor of N = 400). Discarding cycle 0 leaves j = 1..3:
    // mean pi c w X^2 1.2, sample sd pi c w X^2 0.1.
    const int n = 400;
    CycleWork work(T, 1);
    for (int i = 0; i <= 4 * n; ++i) {
        const double t = T * i / n;
        const int j = i == 4 * n ? 3 : i / n;
        const double cj = c * (1.0 + 0.1 * j);
        const double x = X * (1.0 - std::cos(w * t));
        work.add(t, x, k * x + cj * X * w * std::sin(w * t));
    }
    REQUIRE(work.completed() == 4);
    const double unit = pi * c * w * X * X * polygon_factor(n);
    CHECK(work.per_cycle()[0] == doctest::Approx(unit).epsilon(1e-9));
    CHECK(work.mean() == doctest::Approx(1.2 * unit).epsilon(1e-9));
    CHECK(work.spread() == doctest::Approx(0.1 * unit).epsilon(1e-7));
    CHECK(work.cycle_start(2) == doctest::Approx(2.0 * T));
}

TEST_CASE("checkpoint: a restored accumulator continues bit for bit") {
    const double dt = T / 313.7;
    CycleWork whole(T), first(T);
    std::vector<double> state;
    int i = 0;
    for (double t = 0.0; t < 3.5 * T; t += dt, ++i) {
        const double x = X * std::sin(w * t), F = k * x + c * X * w * std::cos(w * t);
        whole.add(t, x, F);
        if (t < 1.7 * T) {
            first.add(t, x, F);
            state = first.checkpoint_state();
        } else {
            if (!state.empty()) {
                first = CycleWork(T);
                first.restore_checkpoint_state(state);
                state.clear();
            }
            first.add(t, x, F);
        }
    }
    REQUIRE(whole.completed() == 3);
    CHECK(first.per_cycle() == whole.per_cycle());
    CHECK_THROWS(CycleWork(0.0));
    CycleWork bad(T);
    bad.add(1e-4, 0.0, 0.0);
    CHECK_THROWS(bad.add(1e-4, 0.0, 0.0));
}
