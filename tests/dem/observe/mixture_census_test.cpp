// Mixture census (chapter 3 §IV, Fig 3.4): the random-permutation mean and covariance against
// brute-force enumeration of every labelling of small contact networks (exact), a random
// mixture on a cubic lattice against the binomial x^2, 2x(1-x), (1-x)^2 within the computed
// standard error, the chi^2 distribution over many labellings, and the segregation index at its
// extremes (segregated, alternating).
#include "asperity/dem/observe/mixture_census.hpp"

#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

using namespace asperity::dem::observe;
using asperity::testing::relative;

namespace {

using Edges = std::vector<std::pair<std::size_t, std::size_t>>;

// Nearest neighbours of an nx x ny x nz simple cubic lattice (not periodic: degrees 3 to 6).
Edges cubic_lattice(std::size_t nx, std::size_t ny, std::size_t nz) {
    Edges e;
    const auto id = [&](std::size_t x, std::size_t y, std::size_t z) {
        return x + nx * (y + ny * z);
    };
    for (std::size_t z = 0; z < nz; ++z)
        for (std::size_t y = 0; y < ny; ++y)
            for (std::size_t x = 0; x < nx; ++x) {
                if (x + 1 < nx)
                    e.emplace_back(id(x, y, z), id(x + 1, y, z));
                if (y + 1 < ny)
                    e.emplace_back(id(x, y, z), id(x, y + 1, z));
                if (z + 1 < nz)
                    e.emplace_back(id(x, y, z), id(x, y, z + 1));
            }
    return e;
}

MixtureStatistics census(const std::vector<std::uint32_t>& types, const Edges& edges) {
    MixtureCensus c(types, 0, 1);
    for (const auto& [i, j] : edges)
        c.add_pair(i, j);
    return c.statistics();
}

// Every labelling of n particles with m of type A (0) and the rest B (1), brute force: the
// exact mean, variance and covariance of n_AA, n_AB, n_BB over the uniform permutation null.
struct Moments {
    double mean_aa = 0, mean_ab = 0, mean_bb = 0, var_aa = 0, var_ab = 0, var_bb = 0, cov = 0;
};
Moments enumerate(std::size_t n, std::size_t m, const Edges& edges) {
    std::vector<std::uint32_t> t(n, 1);
    std::fill(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(m), 0u);
    std::sort(t.begin(), t.end());
    double count = 0, s_aa = 0, s_ab = 0, s_bb = 0, q_aa = 0, q_ab = 0, q_bb = 0, q_x = 0;
    do {
        double aa = 0, ab = 0, bb = 0;
        for (const auto& [i, j] : edges)
            (t[i] + t[j] == 0 ? aa : t[i] + t[j] == 1 ? ab : bb) += 1;
        count += 1;
        s_aa += aa, s_ab += ab, s_bb += bb;
        q_aa += aa * aa, q_ab += ab * ab, q_bb += bb * bb, q_x += aa * bb;
    } while (std::next_permutation(t.begin(), t.end()));
    Moments r;
    r.mean_aa = s_aa / count, r.mean_ab = s_ab / count, r.mean_bb = s_bb / count;
    r.var_aa = q_aa / count - r.mean_aa * r.mean_aa;
    r.var_ab = q_ab / count - r.mean_ab * r.mean_ab;
    r.var_bb = q_bb / count - r.mean_bb * r.mean_bb;
    r.cov = q_x / count - r.mean_aa * r.mean_bb;
    return r;
}

void check_against_enumeration(std::size_t n, std::size_t m, const Edges& edges, int freedom) {
    const Moments exact = enumerate(n, m, edges);
    std::vector<std::uint32_t> types(n, 1);
    std::fill(types.begin(), types.begin() + static_cast<std::ptrdiff_t>(m), 0u);
    const MixtureStatistics s = census(types, edges);
    const double big_n = static_cast<double>(edges.size());
    CHECK(s.aa.expected * big_n == relative(exact.mean_aa, 1e-12));
    CHECK(s.ab.expected * big_n == relative(exact.mean_ab, 1e-12));
    CHECK(s.bb.expected * big_n == relative(exact.mean_bb, 1e-12));
    CHECK(std::pow(s.aa.standard_error * big_n, 2) == relative(exact.var_aa, 1e-10));
    CHECK(std::pow(s.ab.standard_error * big_n, 2) == relative(exact.var_ab, 1e-10));
    CHECK(std::pow(s.bb.standard_error * big_n, 2) == relative(exact.var_bb, 1e-10));
    // The covariance enters the chi^2: check the form against the enumerated moments.
    REQUIRE(s.degrees_of_freedom == freedom);
    if (freedom == 1) { // a regular network: n_AA - n_BB is fixed, chi^2 = z_AB^2
        CHECK(std::abs(exact.var_aa * exact.var_bb - exact.cov * exact.cov) <
              1e-9 * exact.var_aa * exact.var_bb);
        const double z =
            (static_cast<double>(s.ab.count) - exact.mean_ab) / std::sqrt(exact.var_ab);
        CHECK(s.chi_squared == relative(z * z, 1e-9));
        CHECK(s.p_value == relative(std::erfc(std::abs(z) / std::sqrt(2.0)), 1e-9));
        return;
    }
    const double da = static_cast<double>(s.aa.count) - exact.mean_aa;
    const double db = static_cast<double>(s.bb.count) - exact.mean_bb;
    const double det = exact.var_aa * exact.var_bb - exact.cov * exact.cov;
    const double chi2 =
        (exact.var_bb * da * da - 2 * exact.cov * da * db + exact.var_aa * db * db) / det;
    CHECK(s.chi_squared == relative(chi2, 1e-9));
    CHECK(s.p_value == relative(std::exp(-chi2 / 2), 1e-9));
}

} // namespace

TEST_CASE("the seed's example: x = 0.25 gives 6.25 % A-A, 37.5 % A-B, 56.25 % B-B") {
    std::vector<std::uint32_t> types(8, 1);
    types[0] = types[1] = 0;
    const MixtureStatistics s = census(types, {{0, 2}, {1, 3}});
    CHECK(s.number_fraction_a == 0.25);
    CHECK(s.aa.binomial == relative(0.0625, 1e-15));
    CHECK(s.ab.binomial == relative(0.375, 1e-15));
    CHECK(s.bb.binomial == relative(0.5625, 1e-15));
    CHECK(s.contacts == 2);
    CHECK(s.ab.count == 2);
    CHECK(s.contact_fraction_a == 0.5);
}

TEST_CASE("mean and covariance are those of every labelling of the contact network") {
    // 2 x 2 x 2 cube (8 particles, 12 contacts, all of degree 3), 3 of them A.
    check_against_enumeration(8, 3, cubic_lattice(2, 2, 2), 1);
    // 3 x 3 x 2 block (18 particles, degrees 3 to 5), 7 A: 31 824 labellings.
    check_against_enumeration(18, 7, cubic_lattice(3, 3, 2), 2);
    // An irregular network: a star of 5 around particle 0, a chain, an isolated particle.
    check_against_enumeration(10, 4, {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}, {5, 6}, {6, 7}}, 2);
}

TEST_CASE("a random mixture on a lattice follows the binomial within the standard error") {
    const Edges edges = cubic_lattice(14, 14, 14); // 2744 particles, 7644 contacts
    std::mt19937_64 rng(7);
    std::bernoulli_distribution is_a(0.3);
    std::vector<std::uint32_t> types(14 * 14 * 14);
    for (auto& t : types)
        t = is_a(rng) ? 0 : 1;
    const MixtureStatistics s = census(types, edges);
    const double x = s.number_fraction_a;
    CHECK(std::abs(x - 0.3) < 0.03); // 3.4 binomial sd of the labels
    // x^2 against the observed fraction, within 3 computed standard errors; the standard
    // errors are small enough that a 10 % error in the expectation would show.
    CHECK(std::abs(s.aa.observed - x * x) < 3 * s.aa.standard_error);
    CHECK(std::abs(s.ab.observed - 2 * x * (1 - x)) < 3 * s.ab.standard_error);
    CHECK(std::abs(s.bb.observed - (1 - x) * (1 - x)) < 3 * s.bb.standard_error);
    CHECK(3 * s.aa.standard_error < 0.1 * x * x);
    CHECK(3 * s.ab.standard_error < 0.1 * 2 * x * (1 - x));
    CHECK(s.p_value > 1e-3);
    CHECK(std::abs(s.segregation_index) < 3 * s.segregation_index_error);
    // The exact mean differs from the binomial by O(1/n) only.
    CHECK(std::abs(s.aa.expected - x * x) < 1e-3 * x * x + x * (1 - x) / 2743.0);
}

TEST_CASE("over many random labellings the chi^2 has mean 2 and z has variance 1") {
    const Edges edges = cubic_lattice(8, 8, 8);
    std::mt19937_64 rng(3);
    std::vector<std::uint32_t> types(512, 1);
    std::fill(types.begin(), types.begin() + 200, 0u); // x = 0.39, fixed
    const int trials = 2000;
    double chi = 0, z2 = 0;
    for (int t = 0; t < trials; ++t) {
        std::shuffle(types.begin(), types.end(), rng);
        const MixtureStatistics s = census(types, edges);
        chi += s.chi_squared;
        z2 += s.ab.z * s.ab.z;
    }
    // Mean of chi^2(2) over 2000: sd 2 / sqrt(2000) = 0.045; of z^2: sd sqrt(2/2000) = 0.032.
    // A 15 % error in the variances shifts them by 0.3 / 0.15, beyond the tolerances (> 3 sd).
    CHECK(std::abs(chi / trials - 2.0) < 0.15);
    CHECK(std::abs(z2 / trials - 1.0) < 0.1);
}

TEST_CASE("segregated and alternating arrangements give the index's extremes") {
    // Two separate blocks, one all A and one all B: no A-B contact, s = 1.
    Edges two_blocks = cubic_lattice(4, 4, 4);
    const std::size_t offset = 64;
    for (const auto& [i, j] : cubic_lattice(4, 4, 4))
        two_blocks.emplace_back(i + offset, j + offset);
    std::vector<std::uint32_t> types(128, 1);
    std::fill(types.begin(), types.begin() + 64, 0u);
    const MixtureStatistics segregated = census(types, two_blocks);
    CHECK(segregated.ab.count == 0);
    CHECK(segregated.segregation_index == 1.0);
    CHECK(segregated.ab.z < -10.0);
    CHECK(segregated.p_value < 1e-20);
    // A checkerboard (x = 1/2) on the bipartite cubic lattice: every contact is A-B, s ~ -1
    // (E[n_AB] = N n_A n_B / (n (n - 1) / 2) = N 64 / 127, so s = 1 - 127/64).
    const Edges cube = cubic_lattice(4, 4, 8);
    std::vector<std::uint32_t> board(128);
    for (std::size_t k = 0; k < 128; ++k)
        board[k] = static_cast<std::uint32_t>((k % 4 + (k / 4) % 4 + k / 16) % 2);
    const MixtureStatistics alternating = census(board, cube);
    CHECK(alternating.ab.count == cube.size());
    CHECK(alternating.segregation_index == relative(1.0 - 127.0 / 64.0, 1e-12));
}

TEST_CASE("other types are left out; bad input is refused") {
    std::vector<std::uint32_t> types{0, 1, 5, 0};
    MixtureCensus c(types, 0, 1);
    c.add_pair(0, 2); // A with a wall particle: not counted
    c.add_pair(0, 1);
    c.add_pair(3, 0);
    MixtureStatistics s = c.statistics();
    CHECK(s.particles_a == 2);
    CHECK(s.particles_b == 1);
    CHECK(s.contacts == 2);
    CHECK(s.aa.count == 1);
    CHECK(s.ab.count == 1);
    c.clear();
    s = c.statistics();
    CHECK(s.contacts == 0);
    CHECK(std::isnan(s.aa.observed));
    CHECK(std::isnan(s.segregation_index));
    CHECK_THROWS_AS(c.add_pair(1, 1), asperity::InvalidParameter);
    CHECK_THROWS_AS(c.add_pair(1, 4), std::out_of_range);
    CHECK_THROWS_AS(MixtureCensus(types, 1, 1), asperity::InvalidParameter);
}
