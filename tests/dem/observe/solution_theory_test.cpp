// Solution theory (chapter 3 §V, Fig 3.5) on synthetic curves: the contact-mixing rule by hand,
// exact recovery of a Redlich-Kister curve and its extremum, the fit's errors against a hand
// propagation, and the ideal / positive / negative criterion calibrated over noisy curves.
#include "asperity/dem/observe/solution_theory.hpp"

#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace asperity::dem::observe;
using asperity::testing::relative;

namespace {

// Points of y(x) at x = 0, 0.1, ..., 1 with one standard error.
template <class F>
std::vector<CompositionPoint> curve(F y, double error) {
    std::vector<CompositionPoint> points;
    for (int k = 0; k <= 10; ++k)
        points.push_back({k / 10.0, y(k / 10.0), error});
    return points;
}

} // namespace

TEST_CASE("contact mixing: y_AB at the mean of y_AA and y_BB is linear in x") {
    // mu_AA = 0.2, mu_BB = 0.05 (§V): mu_AB = 0.125 gives 0.05 + 0.15 x.
    for (const double x : {0.0, 0.25, 0.5, 0.8, 1.0})
        CHECK(contact_mixing(0.2, 0.125, 0.05, x) == relative(0.05 + 0.15 * x, 1e-14));
    // mu_AB = 0.5: W = 2 (0.5) - 0.25 = 0.75; at x = 0.25: 0.05 + 0.0375 + 0.75 x 0.1875.
    CHECK(contact_mixing(0.2, 0.5, 0.05, 0.25) == relative(0.2281250, 1e-14));
    // x = 0.25 weights 6.25 %, 37.5 %, 56.25 % (§IV): 1 x 0.0625 + 2 x 0.375 + 3 x 0.5625.
    CHECK(contact_mixing(1.0, 2.0, 3.0, 0.25) == relative(2.5, 1e-14));
}

TEST_CASE("a curve of the analogy is fitted exactly and gives back y_AB") {
    const auto points =
        curve([](double x) { return 30.0 * contact_mixing(0.2, 0.5, 0.05, x); }, 0.3);
    const SolutionFit f = fit_solution(points);
    CHECK(f.pure_a == relative(6.0, 1e-10));
    CHECK(f.pure_b == relative(1.5, 1e-10));
    CHECK(f.interaction == relative(30.0 * 0.75, 1e-10));
    CHECK(std::abs(f.asymmetry) < 1e-9);
    CHECK(f.effective_pair_value == relative(15.0, 1e-10));
    CHECK(f.deviation == Deviation::positive);
    CHECK(f.chi_squared < 1e-12);
    CHECK(f.degrees_of_freedom == 7);
}

TEST_CASE("an asymmetric Redlich-Kister curve: coefficients and the extremum") {
    // y = 25 (1-x) + 30 x + x(1-x) [12 + 6 (1-2x)]; y' = 5 + 12 (1-2x) + 6 (1 - 6x + 6x^2)
    // = 36 x^2 - 60 x + 23: roots (60 -+ sqrt(3600 - 3312)) / 72 = 0.597630 (and 1.0690).
    const auto y = [](double x) {
        return 25 * (1 - x) + 30 * x + x * (1 - x) * (12 + 6 * (1 - 2 * x));
    };
    const SolutionFit f = fit_solution(curve(y, 0.5));
    CHECK(f.interaction == relative(12.0, 1e-10));
    CHECK(f.asymmetry == relative(6.0, 1e-10));
    CHECK(f.mid_excess == relative(3.0, 1e-10));
    CHECK(f.extremum_x == relative((60 - std::sqrt(288.0)) / 72, 1e-9));
    CHECK(f.value(0.3) == relative(y(0.3), 1e-12));
    // A straight line cannot fit it: chi^2 = 53 > 27.9 (p < 0.001 at 9 degrees of freedom).
    CHECK(f.ideal_chi_squared > 27.9);
    // A monotonic ideal curve has no extremum.
    CHECK(std::isnan(fit_solution(curve([](double x) { return 25 + 5 * x; }, 0.5)).extremum_x));
}

TEST_CASE("three points, one term: W and its error are the hand propagation") {
    // x = 0, 1/2, 1 determine y_B, y_A, W exactly: W = 4 (y_1/2 - (y_0 + y_1)/2),
    // var W = 16 (s_1/2^2 + s_0^2/4 + s_1^2/4).
    const std::vector<CompositionPoint> points{
        {0.0, 20.0, 0.4}, {0.5, 21.0, 0.3}, {1.0, 26.0, 0.2}};
    const SolutionFit f = fit_solution(points, {.excess_terms = 1});
    CHECK(f.interaction == relative(4 * (21.0 - 23.0), 1e-12));
    CHECK(f.interaction_error == relative(4 * std::sqrt(0.09 + 0.16 / 4 + 0.04 / 4), 1e-12));
    CHECK(f.pure_a_error == relative(0.2, 1e-12));
    CHECK(f.degrees_of_freedom == 0);
    // z = -8 / 1.5492 = -5.16: negative deviation.
    CHECK(f.z == relative(-8.0 / (4 * std::sqrt(0.14)), 1e-12));
    CHECK(f.deviation == Deviation::negative);
    CHECK(deviation_name(f.deviation) == "negative");
}

TEST_CASE("noisy curves: 95 % of ideal curves read ideal, clear deviations read their sign") {
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 1.0);
    const double error = 0.5; // degrees
    const int trials = 2000;
    int ideal = 0, positive = 0, negative = 0;
    double pulls = 0;
    const double w = 6.0;
    for (int t = 0; t < trials; ++t) {
        const auto line = curve([&](double x) { return 22 + 6 * x + error * noise(rng); }, error);
        const SolutionFit f = fit_solution(line);
        ideal += f.deviation == Deviation::ideal;
        pulls += f.z * f.z;
        const auto up = curve(
            [&](double x) { return 22 + 6 * x + w * x * (1 - x) + error * noise(rng); }, error);
        positive += fit_solution(up).deviation == Deviation::positive;
        const auto down = curve(
            [&](double x) { return 22 + 6 * x - w * x * (1 - x) + error * noise(rng); }, error);
        negative += fit_solution(down).deviation == Deviation::negative;
    }
    // P(|z| < 2) = 0.9545; binomial sd over 2000 = 0.0047. The pull z^2 has mean 1 (sd 0.032):
    // sd(W) 10 % off moves it by about 0.2, twice the tolerance.
    CHECK(std::abs(ideal / double(trials) - 0.9545) < 0.015);
    CHECK(std::abs(pulls / trials - 1.0) < 0.1);
    // A true excess W is detected with probability Phi(W / sd(W) - 2) (sd(W) is the same for
    // every curve of this design): sd(W) = 1.71 here, so 0.935 for
    // W = 6 (measured: 0.934 and 0.932); binomial sd 0.0055.
    const double sd = fit_solution(curve([](double x) { return x; }, error)).interaction_error;
    const double power = 0.5 * std::erfc(-(w / sd - 2.0) / std::sqrt(2.0));
    CHECK(std::abs(positive / double(trials) - power) < 0.03);
    CHECK(std::abs(negative / double(trials) - power) < 0.03);
}

TEST_CASE("bad points and options are refused") {
    std::vector<CompositionPoint> points{{0.0, 20.0, 0.4}, {0.5, 21.0, 0.3}, {1.0, 26.0, 0.2}};
    CHECK_THROWS_AS(static_cast<void>(fit_solution(points)), asperity::InvalidParameter); // 4 > 3
    CHECK_THROWS_AS(static_cast<void>(fit_solution(points, {.excess_terms = 3})),
                    asperity::InvalidParameter);
    CHECK_THROWS_AS(static_cast<void>(fit_solution(points, {.excess_terms = 1, .z_threshold = 0})),
                    asperity::InvalidParameter);
    points[1].standard_error = 0.0;
    CHECK_THROWS_AS(static_cast<void>(fit_solution(points, {.excess_terms = 1})),
                    asperity::InvalidParameter);
    points[1] = {1.5, 21.0, 0.3};
    CHECK_THROWS_AS(static_cast<void>(fit_solution(points, {.excess_terms = 1})),
                    asperity::InvalidParameter);
    // Repeated compositions do not determine the excess.
    const std::vector<CompositionPoint> two{{0.0, 1, 1}, {0.0, 2, 1}, {1.0, 3, 1}, {1.0, 4, 1}};
    CHECK_THROWS_WITH_AS(static_cast<void>(fit_solution(two, {.excess_terms = 1})),
                         doctest::Contains("distinct compositions"), asperity::InvalidParameter);
}
