// Steady-state detection: a small series worked by hand (block means, their standard error,
// the drift of a line through them), then synthetic series of 10 000 samples with a fixed
// seed: white and correlated (AR(1), correlation time 20 samples) noise without a trend are
// steady; the same noise on a ramp of 10 expected drift errors over the window is not.
#include "asperity/dem/observe/steady_state.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace asperity::dem::observe;

TEST_CASE("steady window of a series worked by hand") {
    // 9 samples in 4 blocks of 2: the first sample (100) is left out. Block means 2, 2, 2, 3:
    // mean 2.25, sd 0.5, mean error 0.5 / 2 = 0.25. Line through (k, m_k): S_xx 5, S_xy 1.5,
    // slope 0.3, drift 4 x 0.3 = 1.2; SS_res = 0.75 - 0.3 x 1.5 = 0.3, slope error
    // sqrt(0.3 / (2 x 5)), drift error 4 sqrt(0.03) = 0.6928: 1.73 drift errors.
    const std::vector<double> s{100, 1, 3, 2, 2, 4, 0, 3, 3};
    const SteadyWindow w = steady_window(s, 4, 3.0);
    CHECK(w.blocks == 4);
    CHECK(w.samples == 8);
    CHECK(w.mean == doctest::Approx(2.25).epsilon(1e-14));
    CHECK(w.mean_error == doctest::Approx(0.25).epsilon(1e-14));
    CHECK(w.drift == doctest::Approx(1.2).epsilon(1e-14));
    CHECK(w.drift_error == doctest::Approx(4.0 * std::sqrt(0.03)).epsilon(1e-14));
    CHECK(w.steady);
    CHECK_FALSE(steady_window(s, 4, 1.7).steady);
    CHECK(steady_window(s, 4, 1.75).steady);
}

namespace {
// x_t = a x_{t-1} + sqrt(1 - a^2) e_t: unit variance, correlation time -1 / ln a samples.
std::vector<double> noise(std::size_t n, double a, std::uint64_t seed) {
    std::mt19937_64 g(seed);
    std::normal_distribution<double> e(0.0, 1.0);
    std::vector<double> x(n);
    double last = 0.0;
    for (double& v : x)
        v = last = a * last + std::sqrt(1.0 - a * a) * e(g);
    return x;
}
} // namespace

TEST_CASE("synthetic series with and without a trend") {
    const std::size_t n = 10000;
    for (const double a : {0.0, std::exp(-1.0 / 20.0)}) {
        CAPTURE(a);
        // Block means of 1000 samples: sd sqrt((1 + a) / ((1 - a) 1000)); a line through 10 of
        // them (S_xx = 82.5) has a drift error 10 sd / sqrt(82.5).
        const double block_sd = std::sqrt((1.0 + a) / ((1.0 - a) * 1000.0));
        const double rise = 10.0 * 10.0 * block_sd / std::sqrt(82.5);
        std::vector<double> flat = noise(n, a, 7), ramp = flat;
        for (std::size_t i = 0; i < n; ++i) {
            flat[i] += 5.0;
            ramp[i] += 5.0 + rise * static_cast<double>(i) / static_cast<double>(n);
        }
        const SteadyWindow steady = steady_window(flat);
        CHECK(steady.steady);
        CHECK(std::abs(steady.mean - 5.0) < 4.0 * steady.mean_error);
        // The error of the mean of n samples of unit variance with correlation time tau is
        // about sqrt((1 + a) / ((1 - a) n)); 10 blocks estimate it to ~25 %.
        const double expected = std::sqrt((1.0 + a) / ((1.0 - a) * static_cast<double>(n)));
        CHECK(steady.mean_error > 0.5 * expected);
        CHECK(steady.mean_error < 1.5 * expected);
        const SteadyWindow trend = steady_window(ramp);
        CHECK_FALSE(trend.steady);
        CHECK(trend.drift == doctest::Approx(steady.drift + rise).epsilon(1e-9));
        CHECK(trend.drift_error == doctest::Approx(steady.drift_error).epsilon(1e-9));
    }
}

TEST_CASE("steady window refuses bad settings") {
    const std::vector<double> s(20, 1.0);
    CHECK_THROWS_WITH_AS((void)steady_window(s, 3), doctest::Contains("blocks"),
                         asperity::InvalidParameter);
    CHECK_THROWS_AS((void)steady_window(s, 10, 0.0), asperity::InvalidParameter);
    CHECK_THROWS_WITH_AS((void)steady_window(std::vector<double>(5, 1.0), 10),
                         doctest::Contains("sample count"), asperity::InvalidParameter);
    CHECK(steady_window(s).steady); // constant: no drift, no error
}
