// Zero crossings, stability, the loaded equilibrium gap and the normalised gap of a solvation
// curve, on synthetic curves whose roots are known in closed form or found here by bisection.
#include "asperity/mc/analysis/solvation_curve.hpp"

#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace asperity;
using namespace asperity::mc::analysis;
using asperity::testing::relative;

namespace {

// A damped oscillation like Fig 5.2: P(h) = a exp(-h / decay) cos(2 pi (h - 7) / period),
// period 3.93 Å. Its zeros are h = 7 + period (1/4 + k/2); at k even the cosine falls through
// zero (dP/dh < 0, stable), at k odd it rises (unstable).
constexpr double amplitude_Pa = 4.0e9, decay_A = 4.0, period_A = 3.93;

double oscillation_Pa(double h) {
    return amplitude_Pa * std::exp(-h / decay_A) *
           std::cos(2.0 * std::numbers::pi * (h - 7.0) / period_A);
}

std::vector<SolvationSample> sampled(double from, double to, double step) {
    std::vector<SolvationSample> curve;
    for (double h = from; h <= to + 1e-9; h += step)
        curve.push_back({h, oscillation_Pa(h), 1.0e6});
    return curve;
}

// The root of oscillation_Pa(h) - level in [lo, hi] by bisection (a sign change assumed).
double bisect(double lo, double hi, double level) {
    const double f_lo = oscillation_Pa(lo) - level;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        ((oscillation_Pa(mid) - level) * f_lo > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace

TEST_CASE("Damped oscillation: zeros at the known gaps, alternately stable") {
    const auto curve = sampled(6.5, 20.0, 0.01);
    const auto zeros = solvation_zero_crossings(curve);
    // 7 + 3.93 (1/4 + k/2) in [6.5, 20]: k = 0..6.
    REQUIRE(zeros.size() == 7);
    for (std::size_t k = 0; k < zeros.size(); ++k) {
        const double expected = 7.0 + period_A * (0.25 + 0.5 * static_cast<double>(k));
        CHECK(zeros[k].gap_A == doctest::Approx(expected).epsilon(1e-5));
        CHECK(zeros[k].stable == (k % 2 == 0));
        CHECK((zeros[k].slope_Pa_per_A < 0.0) == zeros[k].stable);
    }
    // The stable zeros sit a half-integer number of CH2 layers apart ...
    CHECK(normalised_gap(zeros[2].gap_A) - normalised_gap(zeros[0].gap_A) == relative(1.0, 1e-5));
    // ... and the normalised gap is (h - 3.474) / 3.93.
    CHECK(normalised_gap(11.334) == relative(2.0, 1e-12));
    CHECK(normalised_gap(11.334, 3.4, 4.0) == relative(1.9835, 1e-12));
}

TEST_CASE("A straight segment: exact root, slope and the propagated gap error") {
    const std::vector<SolvationSample> line{{10.0, -3.0e7, 2.0e6}, {11.0, 5.0e7, 1.0e6}};
    const auto zeros = solvation_zero_crossings(line);
    REQUIRE(zeros.size() == 1);
    CHECK(zeros[0].gap_A == relative(10.375, 1e-12));
    CHECK(zeros[0].slope_Pa_per_A == relative(8.0e7, 1e-12));
    CHECK_FALSE(zeros[0].stable);
    CHECK(zeros[0].resolved); // both ends > 2 errors from zero
    const std::vector<SolvationSample> noisy{{10.0, -3.0e6, 2.0e6}, {11.0, 5.0e7, 1.0e6}};
    CHECK_FALSE(solvation_zero_crossings(noisy)[0].resolved); // -3e6 is 1.5 errors from 0
    // Independent error: move each end by its error, the root by a finite difference.
    const auto root = [](double p1, double p2) { return 10.0 - p1 / (p2 - p1); };
    const double d1 = root(-3.0e7 + 2.0e6, 5.0e7) - root(-3.0e7, 5.0e7);
    const double d2 = root(-3.0e7, 5.0e7 + 1.0e6) - root(-3.0e7, 5.0e7);
    CHECK(zeros[0].gap_error_A == relative(std::hypot(d1, d2), 0.05)); // linearised vs finite
    const std::vector<SolvationSample> on{{9.0, 1.0e7}, {10.0, 0.0}, {11.0, -1.0e7}};
    const auto touching = solvation_zero_crossings(on);
    REQUIRE(touching.size() == 1);
    CHECK(touching[0].gap_A == 10.0);
    CHECK(touching[0].stable);
}

TEST_CASE("Loaded gap: the widest stable crossing of P_s = P_load (squeezed from above)") {
    const auto curve = sampled(6.5, 20.0, 0.01);
    for (const double load : {2.5e8, 5.0e7}) {
        const auto gap = equilibrium_gap_under_load(curve, load);
        REQUIRE(gap.has_value());
        // Independent: walk down from 20 Å until P(h) first rises through the load.
        double h = 20.0;
        while (oscillation_Pa(h - 0.001) < load)
            h -= 0.001;
        const double expected = bisect(h - 0.001, h, load);
        MESSAGE("load " << load / 1e6 << " MPa: gap " << gap->gap_A << " Å (bisection " << expected
                        << ")");
        CHECK(gap->gap_A == doctest::Approx(expected).epsilon(1e-5));
        CHECK(gap->stable);
        CHECK(oscillation_Pa(gap->gap_A + 0.05) < load); // wider: the load wins
        CHECK(oscillation_Pa(gap->gap_A - 0.05) > load); // narrower: the film pushes back
    }
    CHECK_FALSE(equilibrium_gap_under_load(curve, 1.0e12).has_value());
}

TEST_CASE("Bad curves are refused") {
    using V = std::vector<SolvationSample>;
    CHECK_THROWS_AS((void)solvation_zero_crossings(V{{10.0, 1.0}}), InvalidParameter);
    CHECK_THROWS_AS((void)solvation_zero_crossings(V{{10.0, 1.0}, {9.0, -1.0}}), InvalidParameter);
    CHECK_THROWS_AS((void)solvation_zero_crossings(V{{10.0, 1.0}, {10.0, -1.0}}), InvalidParameter);
    CHECK_THROWS_AS((void)solvation_zero_crossings(V{{10.0, 1.0, -1.0}, {11.0, -1.0}}),
                    InvalidParameter);
    CHECK_THROWS_AS((void)solvation_zero_crossings(V{{10.0, NAN}, {11.0, -1.0}}), InvalidParameter);
    CHECK_THROWS_AS((void)normalised_gap(10.0, 3.4, 0.0), InvalidParameter);
}
