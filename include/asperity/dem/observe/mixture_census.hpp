#pragma once
// Contact analysis of a binary mixture (chapter 3 §IV, Fig 3.4): the fractions of A-A, A-B and
// B-B contacts against random mixing, and a contact segregation index.
//
// Random mixing. The seed's probability analysis takes x = the number fraction of A particles
// (its example: x = 0.25 gives 6.25 % A-A, 37.5 % A-B, 56.25 % B-B contacts), so a random contact
// is A-A, A-B, B-B with probabilities x^2, 2 x (1 - x), (1 - x)^2 (`binomial`). Contacts that share
// a particle are not independent (a particle of Z contacts labels Z of them) and the composition
// of a run is fixed, so the multinomial standard error sqrt(p (1 - p) / N) is not that of the
// census: on a 14^3 cubic lattice at x = 0.3 it is 1.3 (A-A) to 2.1 (B-B) times the exact one.
// The test of random mixing used here is exact instead: the null hypothesis is that the n_A labels
// A are spread over the n = n_A + n_B particles of the observed contact network uniformly at
// random (a random permutation of the labels). With f_k = n_A (n_A - 1) ... (n_A - k + 1) /
// (n (n - 1) ... (n - k + 1)), N contacts, S = sum_i d_i (d_i - 1) ordered pairs of contacts that
// share a particle (d_i = contacts of particle i) and D = N (N - 1) - S ordered pairs of disjoint
// contacts:
//   E[n_AA] = N f_2,   Var[n_AA] = N f_2 + S f_3 + D f_4 - (N f_2)^2,
// B-B the same with n_B, Cov[n_AA, n_BB] = D n_A(n_A-1) n_B(n_B-1) / (n(n-1)(n-2)(n-3))
// - E[n_AA] E[n_BB], and n_AB = N - n_AA - n_BB. E[n_AA]/N -> x^2 for large n. Each pair type has
// a z-score (observed - expected) / sd; chi_squared is the quadratic form of (n_AA, n_BB) in the
// inverse covariance (2 degrees of freedom: p = exp(-chi^2 / 2); where every particle has the
// same number of contacts n_AA - n_BB is fixed and chi^2 = z_AB^2 has 1).
//
// Segregation index (grid-free, from the census itself, like the first-shell Warren-Cowley order
// parameter): s = 1 - n_AB / E[n_AB]. s = 0 for random mixing (within its standard error
// sd[n_AB] / E[n_AB]), s = 1 when no A touches a B (fully segregated), s < 0 when unlike contacts
// are preferred (s = -1 for a perfectly alternating x = 1/2 arrangement). Computed per snapshot,
// it gives the index over time.
//
// Only contacts between two particles of types A or B count; contacts with other types (wall
// particles) and with walls are left out, and the particle counts are those of types A and B.
#include "asperity/core/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace asperity::dem::observe {

/// One kind of contact (A-A, A-B or B-B) of a MixtureCensus.
struct PairShare {
    std::size_t count = 0; ///< contacts of this kind
    double observed = 0.0; ///< count / N [-]
    double binomial = 0.0; ///< the seed's random-mixing fraction x^2, 2x(1-x) or (1-x)^2 [-]
    double expected = 0.0; ///< exact random-permutation mean / N [-] (-> binomial for large n)
    double standard_error = 0.0; ///< random-permutation standard deviation / N [-]
    double z = 0.0;              ///< (observed - expected) / standard_error; 0 when that is 0
};

/// The census of one snapshot against random mixing.
struct MixtureStatistics {
    std::size_t particles_a = 0, particles_b = 0;
    std::size_t contacts = 0;        ///< N, between particles of types A and B
    double number_fraction_a = 0.0;  ///< x = n_A / (n_A + n_B) [-] (the seed's composition)
    double contact_fraction_a = 0.0; ///< A's share of contact ends (2 n_AA + n_AB) / (2 N) [-]
    PairShare aa, ab, bb;
    double chi_squared = 0.0;   ///< of (n_AA, n_BB) against random mixing
    int degrees_of_freedom = 0; ///< of chi_squared: 2, 1 (equal contact numbers), 0 (x = 0, 1)
    double p_value = 1.0;       ///< P(chi^2 >= chi_squared): exp(-chi^2/2), or erfc(sqrt(chi^2/2))
    double segregation_index = 0.0;       ///< s = 1 - n_AB / E[n_AB] [-]
    double segregation_index_error = 0.0; ///< sd[n_AB] / E[n_AB] [-]
};

class MixtureCensus {
public:
    /// particle_types[i] is particle i's type; type_a and type_b (distinct) are A and B.
    MixtureCensus(std::span<const std::uint32_t> particle_types, std::uint32_t type_a,
                  std::uint32_t type_b)
        : member_(particle_types.size(), other), degree_(particle_types.size(), 0) {
        if (type_a == type_b)
            throw InvalidParameter("type_b", type_b, "a type other than type_a");
        for (std::size_t i = 0; i < particle_types.size(); ++i) {
            if (particle_types[i] == type_a) {
                member_[i] = a;
                ++particles_[a];
            } else if (particle_types[i] == type_b) {
                member_[i] = b;
                ++particles_[b];
            }
        }
    }

    /// A contact between particles i != j (ignored unless both are A or B).
    void add_pair(std::size_t i, std::size_t j) {
        if (i == j)
            throw InvalidParameter("j", static_cast<double>(j), "a particle other than i");
        const std::uint8_t mi = member_.at(i), mj = member_.at(j);
        if (mi == other || mj == other)
            return;
        ++degree_[i];
        ++degree_[j];
        ++counts_[mi + mj]; // 0: A-A, 1: A-B, 2: B-B
    }

    /// Forgets the contacts (the next snapshot of the same particles).
    void clear() noexcept {
        counts_ = {};
        std::fill(degree_.begin(), degree_.end(), 0);
    }

    [[nodiscard]] MixtureStatistics statistics() const {
        MixtureStatistics s;
        s.particles_a = particles_[a];
        s.particles_b = particles_[b];
        const double na = static_cast<double>(particles_[a]);
        const double nb = static_cast<double>(particles_[b]);
        const double n = na + nb;
        const std::size_t contacts = counts_[0] + counts_[1] + counts_[2];
        s.contacts = contacts;
        const double nan = std::numeric_limits<double>::quiet_NaN();
        s.number_fraction_a = n > 0 ? na / n : nan;
        const double big_n = static_cast<double>(contacts);
        double shared = 0.0; // S
        for (const auto d : degree_)
            shared += static_cast<double>(d) * (static_cast<double>(d) - 1.0);
        const double disjoint = big_n * (big_n - 1.0) - shared; // D
        const double x = s.number_fraction_a;

        const double mean_aa = big_n * falling_ratio(na, n, 2);
        const double mean_bb = big_n * falling_ratio(nb, n, 2);
        const double var_aa = like_variance(na, n, big_n, shared, disjoint);
        const double var_bb = like_variance(nb, n, big_n, shared, disjoint);
        const double both =
            n >= 4 ? na * (na - 1) * nb * (nb - 1) / (n * (n - 1) * (n - 2) * (n - 3)) : 0.0;
        const double cov = disjoint * both - mean_aa * mean_bb;
        const double mean_ab = big_n - mean_aa - mean_bb;
        const double var_ab = std::max(var_aa + var_bb + 2 * cov, 0.0);

        s.aa = share(counts_[0], big_n, x * x, mean_aa, var_aa);
        s.ab = share(counts_[1], big_n, 2 * x * (1 - x), mean_ab, var_ab);
        s.bb = share(counts_[2], big_n, (1 - x) * (1 - x), mean_bb, var_bb);
        if (contacts == 0) {
            s.contact_fraction_a = nan;
            s.segregation_index = s.segregation_index_error = nan;
            return s;
        }
        s.contact_fraction_a =
            (2.0 * static_cast<double>(counts_[0]) + static_cast<double>(counts_[1])) /
            (2.0 * big_n);
        // chi^2 of (n_AA, n_BB) with the 2 x 2 covariance. On a network where every particle
        // has the same number of contacts, 2 n_AA + n_AB = Z n_A is fixed: the covariance is
        // singular and n_AB alone carries the test (1 degree of freedom); no freedom at all
        // for x = 0 or 1.
        const double det = var_aa * var_bb - cov * cov;
        const double da = static_cast<double>(counts_[0]) - mean_aa;
        const double db = static_cast<double>(counts_[2]) - mean_bb;
        if (det > singular * var_aa * var_bb) {
            s.chi_squared = (var_bb * da * da - 2 * cov * da * db + var_aa * db * db) / det;
            s.degrees_of_freedom = 2;
            s.p_value = std::exp(-0.5 * s.chi_squared);
        } else if (var_ab > 0) {
            s.chi_squared = s.ab.z * s.ab.z;
            s.degrees_of_freedom = 1;
            s.p_value = std::erfc(std::sqrt(0.5 * s.chi_squared));
        }
        if (mean_ab > 0) {
            s.segregation_index = 1.0 - static_cast<double>(counts_[1]) / mean_ab;
            s.segregation_index_error = std::sqrt(var_ab) / mean_ab;
        } else {
            s.segregation_index = s.segregation_index_error = nan;
        }
        return s;
    }

private:
    static constexpr std::uint8_t a = 0, b = 1, other = 3;
    // 1 - correlation^2 of n_AA and n_BB below which the covariance counts as singular.
    static constexpr double singular = 1e-9;

    // m (m-1)...(m-k+1) / (n (n-1)...(n-k+1)); 0 when n < k (no such k-tuples exist).
    static double falling_ratio(double m, double n, int k) {
        if (n < k)
            return 0.0;
        double r = 1.0;
        for (int t = 0; t < k; ++t)
            r *= (m - t) / (n - t);
        return std::max(r, 0.0);
    }
    static double like_variance(double m, double n, double big_n, double shared, double disjoint) {
        const double f2 = falling_ratio(m, n, 2);
        const double v = big_n * f2 + shared * falling_ratio(m, n, 3) +
                         disjoint * falling_ratio(m, n, 4) - big_n * big_n * f2 * f2;
        return std::max(v, 0.0); // round-off below an exact 0
    }
    static PairShare share(std::size_t count, double big_n, double binomial, double mean,
                           double variance) {
        PairShare p;
        p.count = count;
        p.binomial = binomial;
        if (big_n == 0) {
            p.observed = p.expected = p.standard_error = std::numeric_limits<double>::quiet_NaN();
            return p;
        }
        p.observed = static_cast<double>(count) / big_n;
        p.expected = mean / big_n;
        p.standard_error = std::sqrt(variance) / big_n;
        const double sd = std::sqrt(variance);
        p.z = sd > 0 ? (static_cast<double>(count) - mean) / sd : 0.0;
        return p;
    }

    std::vector<std::uint8_t> member_;
    std::vector<std::uint32_t> degree_;
    std::array<std::size_t, 2> particles_{};
    std::array<std::size_t, 3> counts_{};
};

} // namespace asperity::dem::observe
