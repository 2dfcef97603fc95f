// The drift test between the halves of a window, on synthetic series whose statistics are known
// in closed form: AR(1) noise x_{t+1} = phi x_t + e_t (e uniform in [-1/2, 1/2), variance 1/12)
// has the stationary variance (1/12) / (1 - phi^2) and the statistical inefficiency
// s = (1 + phi) / (1 - phi), so the standard error of a mean of n samples is
// sqrt(s var / n), independent of any blocking.
#include "asperity/mc/analysis/equilibration_test.hpp"
#include "asperity/mc/random.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace asperity;
using namespace asperity::mc;

namespace {

std::vector<double> ar1(double phi, std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    std::vector<double> x(n);
    double v = 0.0;
    for (std::size_t i = 0; i < 1000; ++i) // start in the stationary state
        v = phi * v + (uniform01(rng) - 0.5);
    for (double& xi : x) {
        v = phi * v + (uniform01(rng) - 0.5);
        xi = v;
    }
    return x;
}

double analytic_error(double phi, std::size_t n) {
    const double var = (1.0 / 12.0) / (1.0 - phi * phi);
    return std::sqrt(var * (1.0 + phi) / (1.0 - phi) / static_cast<double>(n));
}

// The error of the mean from a fixed block length b, written out here: sqrt(var(block means) /
// number of blocks).
double fixed_block_error(const std::vector<double>& x, std::size_t b) {
    const std::size_t blocks = x.size() / b;
    std::vector<double> means(blocks, 0.0);
    for (std::size_t k = 0; k < blocks; ++k) {
        for (std::size_t i = 0; i < b; ++i)
            means[k] += x[k * b + i];
        means[k] /= static_cast<double>(b);
    }
    double mean = 0.0;
    for (double m : means)
        mean += m;
    mean /= static_cast<double>(blocks);
    double spread = 0.0;
    for (double m : means)
        spread += (m - mean) * (m - mean);
    return std::sqrt(spread / static_cast<double>(blocks - 1) / static_cast<double>(blocks));
}

} // namespace

TEST_CASE("Stationary correlated series pass, a drift of a few errors fails") {
    const double phi = 0.9;
    const std::size_t n = 1 << 16;
    const double error = analytic_error(phi, n); // of the whole window's mean
    int passed = 0, drift_caught = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        std::vector<double> x = ar1(phi, n, seed);
        const analysis::DriftTest flat = analysis::drift_test(x);
        passed += flat.equilibrated;
        // A linear trend rising by D = 24 errors E of the whole mean over the window: the halves'
        // means differ by D / 2, each half's error is sqrt(2) E, combined 2 E, so z ~ D / 4E = 6.
        for (std::size_t i = 0; i < n; ++i)
            x[i] += 24.0 * error * static_cast<double>(i) / static_cast<double>(n);
        const analysis::DriftTest trend = analysis::drift_test(x);
        drift_caught += !trend.equilibrated;
        CHECK(trend.second_mean > trend.first_mean);
    }
    // z_max = 3: a false alarm has probability ~ 0.3 % per series (0.05 expected in 20).
    CHECK(passed >= 19);
    CHECK(drift_caught == 20);
}

TEST_CASE("Halves, means and the degenerate cases") {
    analysis::WindowAverage w(6);
    for (double x : {1.0, 2.0, 3.0, 5.0, 6.0, 7.0})
        w.add(x);
    CHECK(w.full());
    CHECK_THROWS_AS(w.add(1.0), InvalidParameter);
    CHECK(w.whole().mean() == doctest::Approx(4.0));
    const analysis::DriftTest t = w.drift();
    CHECK(t.first_mean == doctest::Approx(2.0));
    CHECK(t.second_mean == doctest::Approx(6.0));

    const std::vector<double> same(64, 3.0), steps = [] {
        std::vector<double> v(64, 3.0);
        for (std::size_t i = 32; i < 64; ++i)
            v[i] = 4.0;
        return v;
    }();
    CHECK(analysis::drift_test(same).z == 0.0);
    CHECK(analysis::drift_test(same).equilibrated);
    CHECK(analysis::drift_test(steps).z == std::numeric_limits<double>::infinity());
    CHECK_FALSE(analysis::drift_test(steps).equilibrated);
    CHECK_THROWS_AS(analysis::WindowAverage(1), InvalidParameter);
}

TEST_CASE("The window's error does not shrink with shorter blocks (AR(1), s = (1+phi)/(1-phi))") {
    for (const double phi : {0.5, 0.9}) {
        CAPTURE(phi);
        const std::size_t n = 1 << 20;
        const std::vector<double> x = ar1(phi, n, 3);
        analysis::WindowAverage w(n);
        for (double xi : x)
            w.add(xi);
        const double exact = analytic_error(phi, n);
        // Fixed short blocks underestimate: b = 1 by sqrt(s) (sqrt(3) and sqrt(19)).
        const double naive = fixed_block_error(x, 1);
        CHECK(naive == doctest::Approx(exact / std::sqrt((1 + phi) / (1 - phi))).epsilon(0.05));
        double previous = 0.0;
        for (std::size_t b = 1; b <= 16; b *= 2) { // shorter blocks: smaller (wrong) errors
            const double e = fixed_block_error(x, b);
            CHECK(e > previous);
            previous = e;
        }
        // The window's error uses the estimated inefficiency: the plateau, not a block length.
        // 15 % on the error (32 % on s) tells s = 19 from 1 and from the b = 16 estimate.
        CHECK(w.whole().error() == doctest::Approx(exact).epsilon(0.15));
        CHECK(w.whole().error() >= 0.9 * fixed_block_error(x, 1024));
    }
}
