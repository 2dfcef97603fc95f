#pragma once
// Granular solution theory (chapter 3 §V, Fig 3.5): a bulk property y (the angle of repose, a
// viscosity) against the composition x = number fraction of A, classified as ideal (linear in x
// between the pure components), or as a positive or negative deviation from it, as the seed reads
// Fig 3.5 in the language of chemical solutions.
//
// The analogy made explicit. If each contact contributed its pair's value, y would follow the
// contact fractions of a random mixture (§IV, Fig 3.4):
//   y(x) = y_AA x^2 + y_AB 2x(1-x) + y_BB (1-x)^2 = y_AA x + y_BB (1-x) + W x(1-x),
//   W = 2 y_AB - y_AA - y_BB                                             (contact_mixing)
// (the quadratic mixing rule of a van der Waals fluid, a_mix = sum x_i x_j a_ij). W is the
// interchange parameter of a regular solution: the excess y^E = y - ideal is W x(1-x), zero (the
// ideal, linear curve) exactly when y_AB is the mean of y_AA and y_BB, as the seed finds for
// mu_AB near the mean of mu_AA and mu_BB. The seed's curves are not symmetric (the angle is not
// linear in mu, Fig 3.3), so the excess is fitted in the Redlich-Kister form with an asymmetry
// term:
//   y(x) = y_A x + y_B (1 - x) + x (1 - x) [W + W_1 (1 - 2x)]            (fit_solution)
// by weighted least squares with the given standard errors (taken as they are: the reduced
// chi^2 of the fit says whether they are consistent with the scatter). The mid-composition
// excess y^E(1/2) = W/4 does not depend on W_1.
//
// Criterion: z = W / sd(W) (equivalently the mid-composition excess over its standard error);
// |z| < z_threshold (default 2, about 95 % for an ideal curve) is ideal, z >= z_threshold a
// positive deviation, z <= -z_threshold a negative one. The effective A-B value of the analogy is
// y_AB = (y_A + y_B + W)/2.
#include "asperity/core/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace asperity::dem::observe {

/// One measured point of a property against composition.
struct CompositionPoint {
    double x_a = 0.0;            ///< number fraction of A [-], [0, 1]
    double value = 0.0;          ///< the property (e.g. angle of repose [degrees])
    double standard_error = 0.0; ///< of value, > 0 (same unit)
};

enum class Deviation { ideal, positive, negative };

[[nodiscard]] constexpr std::string_view deviation_name(Deviation d) noexcept {
    return d == Deviation::ideal ? "ideal" : d == Deviation::positive ? "positive" : "negative";
}

struct SolutionFitOptions {
    /// Terms of the excess: 1 (regular solution, W x(1-x)) or 2 (Redlich-Kister, + W_1).
    int excess_terms = 2;
    double z_threshold = 2.0; ///< |W| / sd(W) below which the curve is ideal, > 0
};

/// A fitted curve; errors are standard errors from the fit's covariance.
struct SolutionFit {
    double pure_a = 0.0, pure_a_error = 0.0;           ///< y_A = y(1)
    double pure_b = 0.0, pure_b_error = 0.0;           ///< y_B = y(0)
    double interaction = 0.0, interaction_error = 0.0; ///< W = 4 y^E(1/2)
    double asymmetry = 0.0, asymmetry_error = 0.0;     ///< W_1 (0 with one excess term)
    double mid_excess = 0.0, mid_excess_error = 0.0;   ///< y^E(1/2) = W / 4
    double z = 0.0;                                    ///< W / sd(W)
    Deviation deviation = Deviation::ideal;
    double effective_pair_value = 0.0; ///< y_AB = (y_A + y_B + W)/2 of the analogy
    double chi_squared = 0.0;          ///< of this fit
    int degrees_of_freedom = 0;        ///< points - parameters
    double ideal_chi_squared = 0.0;    ///< of the best straight line (W = W_1 = 0)
    /// The fitted curve's extremum in (0, 1) nearest x = 1/2 (a maximum or minimum), NaN if
    /// the curve is monotonic.
    double extremum_x = std::numeric_limits<double>::quiet_NaN();

    [[nodiscard]] double excess(double x) const noexcept {
        return x * (1 - x) * (interaction + asymmetry * (1 - 2 * x));
    }
    [[nodiscard]] double value(double x) const noexcept {
        return pure_a * x + pure_b * (1 - x) + excess(x);
    }
};

/// y of a random mixture whose contacts contribute their pair's value (see above).
[[nodiscard]] constexpr double contact_mixing(double y_aa, double y_ab, double y_bb,
                                              double x_a) noexcept {
    return y_aa * x_a * x_a + 2 * y_ab * x_a * (1 - x_a) + y_bb * (1 - x_a) * (1 - x_a);
}

namespace detail {

// Basis of the fit at x: y_A, y_B, W, W_1.
[[nodiscard]] inline std::array<double, 4> solution_basis(double x) noexcept {
    return {x, 1 - x, x * (1 - x), x * (1 - x) * (1 - 2 * x)};
}

struct LeastSquares {
    Eigen::VectorXd coefficients;
    Eigen::MatrixXd covariance;
    double chi_squared = 0.0;
};

// Weighted least squares with the first k basis functions (independent polynomials of degree
// < k: k distinct compositions determine them).
[[nodiscard]] inline LeastSquares fit_basis(std::span<const CompositionPoint> points, int k) {
    Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(k, k);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(k);
    for (const auto& p : points) {
        const auto f = solution_basis(p.x_a);
        const double w = 1.0 / (p.standard_error * p.standard_error);
        for (int r = 0; r < k; ++r) {
            rhs(r) += w * f[r] * p.value;
            for (int c = 0; c < k; ++c)
                normal(r, c) += w * f[r] * f[c];
        }
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(normal);
    LeastSquares out;
    out.coefficients = ldlt.solve(rhs);
    out.covariance = ldlt.solve(Eigen::MatrixXd::Identity(k, k));
    for (const auto& p : points) {
        const auto f = solution_basis(p.x_a);
        double y = 0.0;
        for (int r = 0; r < k; ++r)
            y += out.coefficients(r) * f[r];
        const double residual = (p.value - y) / p.standard_error;
        out.chi_squared += residual * residual;
    }
    return out;
}

// The simple root of y'(x) = (y_A - y_B) + W (1 - 2x) + W_1 (1 - 6x + 6x^2) in (0, 1) nearest
// x = 1/2 (a simple root is a maximum or a minimum), NaN if there is none.
[[nodiscard]] inline double interior_extremum(const SolutionFit& f) noexcept {
    const double c2 = 6 * f.asymmetry, c1 = -2 * f.interaction - 6 * f.asymmetry;
    const double c0 = f.pure_a - f.pure_b + f.interaction + f.asymmetry;
    double roots[2];
    int count = 0;
    if (std::abs(c2) > 1e-12 * (std::abs(c1) + std::abs(c0))) {
        const double disc = c1 * c1 - 4 * c2 * c0;
        if (disc > 0) { // two simple roots, without cancellation
            const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
            roots[count++] = q / c2;
            roots[count++] = c0 / q;
        }
    } else if (c1 != 0) {
        roots[count++] = -c0 / c1;
    }
    double best = std::numeric_limits<double>::quiet_NaN();
    for (int r = 0; r < count; ++r)
        if (roots[r] > 0 && roots[r] < 1 &&
            (std::isnan(best) || std::abs(roots[r] - 0.5) < std::abs(best - 0.5)))
            best = roots[r];
    return best;
}

} // namespace detail

/// Fits and classifies one curve (see above). Each point: x_a in [0, 1], a finite value, a
/// standard error in (0, inf); at least 2 + excess_terms distinct compositions.
[[nodiscard]] inline SolutionFit fit_solution(std::span<const CompositionPoint> points,
                                              const SolutionFitOptions& options = {}) {
    check::in_range("excess_terms", options.excess_terms, 1, 2);
    check::positive("z_threshold", options.z_threshold);
    for (const auto& p : points) {
        check::in_range("x_a", p.x_a, 0.0, 1.0);
        check::finite("value", p.value);
        check::positive("standard_error", p.standard_error);
    }
    const int k = 2 + options.excess_terms;
    std::vector<double> compositions;
    for (const auto& p : points)
        compositions.push_back(p.x_a);
    std::sort(compositions.begin(), compositions.end());
    const auto distinct =
        std::unique(compositions.begin(), compositions.end()) - compositions.begin();
    if (distinct < k)
        throw InvalidParameter("distinct compositions", static_cast<double>(distinct),
                               "[2 + excess_terms = " + std::to_string(k) + ", inf)");
    const detail::LeastSquares full = detail::fit_basis(points, k);
    SolutionFit f;
    const auto error = [&](int r) { return std::sqrt(full.covariance(r, r)); };
    f.pure_a = full.coefficients(0), f.pure_a_error = error(0);
    f.pure_b = full.coefficients(1), f.pure_b_error = error(1);
    f.interaction = full.coefficients(2), f.interaction_error = error(2);
    if (k == 4)
        f.asymmetry = full.coefficients(3), f.asymmetry_error = error(3);
    f.mid_excess = f.interaction / 4, f.mid_excess_error = f.interaction_error / 4;
    f.z = f.interaction / f.interaction_error;
    f.deviation = f.z >= options.z_threshold    ? Deviation::positive
                  : f.z <= -options.z_threshold ? Deviation::negative
                                                : Deviation::ideal;
    f.effective_pair_value = (f.pure_a + f.pure_b + f.interaction) / 2;
    f.chi_squared = full.chi_squared;
    f.degrees_of_freedom = static_cast<int>(points.size()) - k;
    f.ideal_chi_squared = detail::fit_basis(points, 2).chi_squared;
    f.extremum_x = detail::interior_extremum(f);
    return f;
}

} // namespace asperity::dem::observe
