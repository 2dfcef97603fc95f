// The gap move (5.2) against the distribution it must sample. N ideal rigid molecules (no
// wall-fluid, fluid-fluid or wall-wall energy) at fixed N in a slit of area A under a normal
// stress P_zz: with every centre of mass scaled with the gap, the scaled coordinates s = z / h
// are uniform and independent of h, and
//     p(h) ∝ h^N exp(-beta P_zz A h),   h > h_min,
// a Gamma(N + 1, rate beta P_zz A) truncated below h_min. The test system is written here (zero
// energy, its own unit conversion from k_B), the Gamma CDF is the closed form for an integer
// shape, and the statistics (statistical inefficiency, Kolmogorov-Smirnov distance) are computed
// here too, so nothing but the move itself is taken from the library.
//
// Power: with n ~ 1e5 nearly independent samples the mean of Gamma(11) has a relative standard
// error 0.30 / sqrt(n) ~ 1e-3, so a 1 % change of P_zz or A (the rate is their product) moves
// the mean by ~10 standard errors; the Kolmogorov-Smirnov distance of such a change,
// ~0.013, is ~4 times the 0.1 % critical value 1.95 / sqrt(n). Both perturbations are checked
// to be rejected below.
#include "asperity/mc/ensemble/grand_isostress.hpp"
#include "asperity/mc/move/gap_fluctuation.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

using namespace asperity;
using namespace asperity::mc;

namespace {

constexpr double boltzmann_J_per_K = 1.380649e-23;

// N rigid dimers of unequal site masses (so the centre of mass is not the midpoint) that
// interact with nothing.
class IdealSlit {
public:
    IdealSlit(double gap_A, double area_A2, double minimum_gap_A)
        : gap_A_(gap_A), area_A2_(area_A2), minimum_gap_A_(minimum_gap_A) {
        species_.name = "dimer";
        species_.site_types = {0, 1};
        species_.bond_length_A = 1.54;
    }
    [[nodiscard]] const ChainSpecies& species() const { return species_; }
    [[nodiscard]] double site_external_energy_K(std::size_t, const Vec3&, std::size_t) const {
        return 0.0;
    }
    [[nodiscard]] double site_intramolecular_energy_K(std::size_t, const Vec3&,
                                                      std::span<const Vec3>, std::size_t,
                                                      std::size_t) const {
        return 0.0;
    }
    [[nodiscard]] Vec3 random_insertion_point(Rng& rng) const {
        return {uniform01(rng), uniform01(rng), gap_A_ * uniform01(rng)};
    }
    [[nodiscard]] double insertion_volume_A3() const { return area_A2_ * gap_A_; }
    [[nodiscard]] std::size_t molecule_count() const { return sites_.size(); }
    void copy_molecule_sites(std::size_t m, std::vector<Vec3>& out) const { out = sites_[m]; }
    [[nodiscard]] double tail_energy_change_K(int) const { return 0.0; }
    [[nodiscard]] double site_mass_g_per_mol(std::size_t type) const {
        return type == 0 ? 15.035 : 1.008;
    }
    [[nodiscard]] double bonded_energy_K(std::span<const Vec3>) const { return 0.0; }
    [[nodiscard]] double total_energy_K() const { return 0.0; }
    void add_molecule(std::span<const Vec3> s) { sites_.emplace_back(s.begin(), s.end()); }
    void remove_molecule(std::size_t m) { sites_.erase(sites_.begin() + static_cast<long>(m)); }
    void set_molecule_sites(std::size_t m, std::span<const Vec3> s) {
        sites_[m].assign(s.begin(), s.end());
    }
    [[nodiscard]] double gap_A() const { return gap_A_; }
    [[nodiscard]] double wall_area_A2() const { return area_A2_; }
    [[nodiscard]] double minimum_gap_A() const { return minimum_gap_A_; }
    void set_gap_A(double h) { gap_A_ = h; }

    /// Mass-weighted centre z of molecule m [Å], computed here.
    [[nodiscard]] double centre_z_A(std::size_t m) const {
        const double m0 = site_mass_g_per_mol(0), m1 = site_mass_g_per_mol(1);
        return (m0 * sites_[m][0].z() + m1 * sites_[m][1].z()) / (m0 + m1);
    }

private:
    ChainSpecies species_;
    double gap_A_, area_A2_, minimum_gap_A_;
    std::vector<std::vector<Vec3>> sites_;
};
static_assert(GapSystem<IdealSlit>);

/// Regularised lower incomplete gamma P(k, x) for an integer shape k >= 1:
/// 1 - exp(-x) sum_{j < k} x^j / j!.
double gamma_cdf(int shape, double x) {
    if (x <= 0.0)
        return 0.0;
    double term = 1.0, sum = 1.0;
    for (int j = 1; j < shape; ++j) {
        term *= x / j;
        sum += term;
    }
    return 1.0 - std::exp(-x) * sum;
}

struct Chain {
    std::vector<double> h; ///< the gap [Å] every `thin` attempts
    double acceptance = 0.0;
    double max_fraction_drift = 0.0; ///< largest change of a centre's z / h over the run
};

// Rate beta P_zz A [1/Å] with k_B in J/K and 1 Å^3 = 1e-30 m^3.
double rate_per_A(double temperature_K, double stress_Pa, double area_A2) {
    return stress_Pa * area_A2 * 1e-30 / (boltzmann_J_per_K * temperature_K);
}

Chain run_chain(std::size_t molecules, double start_A, double minimum_A, double stress_Pa,
                double max_change_A, std::size_t samples, std::size_t thin) {
    const double temperature_K = 300.0, area_A2 = 400.0;
    IdealSlit slit(start_A, area_A2, minimum_A);
    Rng rng(20261222);
    std::vector<double> fraction;
    for (std::size_t m = 0; m < molecules; ++m) {
        const double x = 20.0 * uniform01(rng), y = 20.0 * uniform01(rng);
        const double z = start_A * (0.05 + 0.9 * uniform01(rng));
        slit.add_molecule(std::vector<Vec3>{Vec3(x, y, z), Vec3(x + 0.9, y, z + 1.25)});
        fraction.push_back(slit.centre_z_A(m) / start_A);
    }
    const GrandIsostress ensemble(temperature_K, 1.0e5, stress_Pa);
    GapFluctuation move(max_change_A);
    MoveContext<IdealSlit, GrandIsostress> context{slit, ensemble, rng};
    std::size_t accepted = 0, attempted = 0;
    for (std::size_t i = 0; i < 2000; ++i) // burn-in
        (void)move.attempt(context);
    Chain chain;
    chain.h.reserve(samples);
    for (std::size_t s = 0; s < samples; ++s) {
        for (std::size_t t = 0; t < thin; ++t, ++attempted)
            accepted += move.attempt(context).accepted ? 1 : 0;
        chain.h.push_back(slit.gap_A());
    }
    chain.acceptance = static_cast<double>(accepted) / static_cast<double>(attempted);
    for (std::size_t m = 0; m < molecules; ++m)
        chain.max_fraction_drift = std::max(
            chain.max_fraction_drift, std::abs(slit.centre_z_A(m) / slit.gap_A() - fraction[m]));
    return chain;
}

double mean_of(const std::vector<double>& x) {
    double sum = 0.0;
    for (double v : x)
        sum += v;
    return sum / static_cast<double>(x.size());
}

double variance_of(const std::vector<double>& x) {
    const double mean = mean_of(x);
    double sum = 0.0;
    for (double v : x)
        sum += (v - mean) * (v - mean);
    return sum / static_cast<double>(x.size() - 1);
}

// Statistical inefficiency by block averaging: block length times the variance of block means
// over the variance of the samples (1 for independent samples).
double statistical_inefficiency(const std::vector<double>& x, std::size_t block) {
    std::vector<double> means;
    for (std::size_t b = 0; (b + 1) * block <= x.size(); ++b) {
        double sum = 0.0;
        for (std::size_t i = b * block; i < (b + 1) * block; ++i)
            sum += x[i];
        means.push_back(sum / static_cast<double>(block));
    }
    return static_cast<double>(block) * variance_of(means) / variance_of(x);
}

// Kolmogorov-Smirnov distance of the samples from Gamma(shape, rate) truncated below h_min.
double ks_distance(std::vector<double> x, int shape, double rate, double minimum_A) {
    std::sort(x.begin(), x.end());
    const double below = gamma_cdf(shape, rate * minimum_A);
    const double n = static_cast<double>(x.size());
    double d = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double f = (gamma_cdf(shape, rate * x[i]) - below) / (1.0 - below);
        d = std::max({d, std::abs(f - static_cast<double>(i) / n),
                      std::abs(static_cast<double>(i + 1) / n - f)});
    }
    return d;
}

struct Verdict {
    double mean_z;     ///< (sample mean - expected) / standard error
    double variance_z; ///< the same for the variance
    double ks_scaled;  ///< sqrt(n_eff) D, to compare with 1.95 (0.1 % level)
};

// Untruncated Gamma(N + 1, rate): mean k / rate, variance k / rate^2, and the variance of the
// sample variance sigma^4 (2 + 6 / k) / n (excess kurtosis 6 / k).
Verdict judge(const std::vector<double>& h, std::size_t molecules, double rate, double g) {
    const double k = static_cast<double>(molecules + 1);
    const double n_eff = static_cast<double>(h.size()) / g;
    const double mean = k / rate, variance = k / (rate * rate);
    const double mean_error = std::sqrt(variance / n_eff);
    const double variance_error = variance * std::sqrt((2.0 + 6.0 / k) / n_eff);
    return {(mean_of(h) - mean) / mean_error, (variance_of(h) - variance) / variance_error,
            std::sqrt(n_eff) * ks_distance(h, static_cast<int>(k), rate, 0.0)};
}

} // namespace

TEST_CASE("Gamma CDF written here: P(1, x) = 1 - exp(-x), P(3, 2) by hand") {
    CHECK(gamma_cdf(1, 0.7) == doctest::Approx(1.0 - std::exp(-0.7)).epsilon(1e-14));
    CHECK(gamma_cdf(3, 2.0) == doctest::Approx(1.0 - 5.0 * std::exp(-2.0)).epsilon(1e-14));
}

TEST_CASE("Ten ideal dimers: h ~ Gamma(N + 1, beta P_zz A), and a 1 % change is rejected") {
    const std::size_t n = 10;
    const double stress_Pa = 5.0e6, area_A2 = 400.0;
    const double rate = rate_per_A(300.0, stress_Pa, area_A2); // ~0.48 / Å, mean ~23 Å, sd ~7 Å
    const Chain chain = run_chain(n, 20.0, 1.0, stress_Pa, 12.0, 100000, 8);
    const double g = statistical_inefficiency(chain.h, 500);
    const Verdict v = judge(chain.h, n, rate, g);
    MESSAGE("acceptance " << chain.acceptance << ", inefficiency " << g << ", mean z " << v.mean_z
                          << ", variance z " << v.variance_z << ", sqrt(n) D " << v.ks_scaled);
    CHECK(chain.acceptance > 0.2);
    CHECK(g < 3.0); // thinned nearly to independence; g still enters every error
    CHECK(std::abs(v.mean_z) < 4.0);
    CHECK(std::abs(v.variance_z) < 4.0);
    CHECK(v.ks_scaled < 1.95);
    // Every centre of mass keeps its scaled height z / h (the rigid-body scaling of (5.2)).
    CHECK(chain.max_fraction_drift < 1e-9);
    // Power: the same samples judged against P_zz (or A) off by 1 % either way.
    for (const double factor : {1.01, 0.99}) {
        const Verdict off = judge(chain.h, n, rate * factor, g);
        MESSAGE("rate x " << factor << ": mean z " << off.mean_z << ", sqrt(n) D "
                          << off.ks_scaled);
        CHECK(std::abs(off.mean_z) > 6.0);
        CHECK(off.ks_scaled > 1.95);
    }
}

TEST_CASE("Empty slit: h - h_min is exponential with mean 1 / (beta P_zz A)") {
    const double stress_Pa = 2.0e6, area_A2 = 400.0, minimum_A = 3.0;
    const double rate = rate_per_A(300.0, stress_Pa, area_A2); // ~0.19 / Å
    const Chain chain = run_chain(0, 8.0, minimum_A, stress_Pa, 10.0, 60000, 6);
    std::vector<double> excess;
    for (double h : chain.h)
        excess.push_back(h - minimum_A);
    const double g = statistical_inefficiency(excess, 500);
    const Verdict v = judge(excess, 0, rate, g);
    MESSAGE("inefficiency " << g << ", mean z " << v.mean_z << ", sqrt(n) D " << v.ks_scaled);
    CHECK(std::abs(v.mean_z) < 4.0);
    CHECK(std::abs(v.variance_z) < 4.0);
    CHECK(v.ks_scaled < 1.95); // the support and the N = 0 exponent; power is in the N = 10 case
}

TEST_CASE("A lower bound near the mode truncates the Gamma (moves below h_min rejected)") {
    const std::size_t n = 4;
    const double stress_Pa = 5.0e6, area_A2 = 400.0, minimum_A = 8.0;
    const double rate = rate_per_A(300.0, stress_Pa, area_A2); // mode N / rate ~ 8.3 Å
    const Chain chain = run_chain(n, 10.0, minimum_A, stress_Pa, 6.0, 60000, 6);
    CHECK(*std::min_element(chain.h.begin(), chain.h.end()) > minimum_A);
    const double g = statistical_inefficiency(chain.h, 500);
    const double d = ks_distance(chain.h, static_cast<int>(n + 1), rate, minimum_A);
    const double untruncated = ks_distance(chain.h, static_cast<int>(n + 1), rate, 0.0);
    const double root_n = std::sqrt(static_cast<double>(chain.h.size()) / g);
    MESSAGE("inefficiency " << g << ", sqrt(n) D truncated " << root_n * d << ", untruncated "
                            << root_n * untruncated);
    CHECK(root_n * d < 1.95);
    CHECK(root_n * untruncated > 1.95);
}
