#pragma once
// Polanyi potential theory and the Dubinin-Radushkevich (D-R) characteristic curve (chapter 6
// §IV.C). The adsorption potential (6.4), written with fugacities so that it holds for a
// non-ideal reservoir,
//     epsilon = R T ln(f_s / f)   [J/mol],
// is the work to compress the reservoir from its fugacity f to the saturation fugacity f_s.
// Below the critical temperature f_s is the Peng-Robinson fugacity at the saturation pressure
// (equal in the liquid and the vapour there). Above it there is no saturation; Dubinin's
// pseudo-saturation pressure
//     P_s = P_c (T / T_c)^2
// stands in, and f_s is the Peng-Robinson fugacity at (T, P_s). Both branches reach (T_c, P_c)
// at the critical point, so P_s and f_s are continuous in T there (their slopes are not).
//
// Isotherms of different adsorbates collapse onto one characteristic curve when the loading is
// divided by the loading at saturation and epsilon by an affinity coefficient beta; the seed
// takes beta inversely proportional to the saturation loading, beta_i = L_ref / L_i (Fig 6.15:
// 0.53, 1.00 and 2.67 for ethane, pentane and pentadecane with pentane the reference). The D-R
// form of that curve,
//     W = W0 exp(-(epsilon / (beta E0))^2),
// is fitted by linear least squares on ln W = ln W0 - epsilon^2 / (beta E0)^2.
#include "asperity/core/error.hpp"
#include "asperity/thermo/peng_robinson.hpp"

#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace asperity::thermo {

/// Dubinin's pseudo-saturation pressure P_c (T / T_c)^2 [Pa] for a temperature T [K] > 0.
[[nodiscard]] inline double dubinin_pseudo_saturation_pressure_Pa(const CriticalConstants& species,
                                                                  double temperature_K) {
    check::positive("temperature_K", temperature_K, "K");
    const double reduced = temperature_K / species.critical_temperature_K;
    return species.critical_pressure_Pa * reduced * reduced;
}

/// The saturation pressure [Pa] of epsilon (6.4): Peng-Robinson's vapour pressure below T_c,
/// Dubinin's pseudo-saturation pressure at and above T_c.
[[nodiscard]] inline double polanyi_saturation_pressure_Pa(const PengRobinson& eos,
                                                           double temperature_K) {
    check::positive("temperature_K", temperature_K, "K");
    if (temperature_K < eos.species().critical_temperature_K)
        return eos.saturation_pressure_Pa(temperature_K);
    return dubinin_pseudo_saturation_pressure_Pa(eos.species(), temperature_K);
}

/// The saturation fugacity f_s [Pa]: the Peng-Robinson fugacity at polanyi_saturation_pressure_Pa.
[[nodiscard]] inline double polanyi_saturation_fugacity_Pa(const PengRobinson& eos,
                                                           double temperature_K) {
    return eos.fugacity_Pa(temperature_K, polanyi_saturation_pressure_Pa(eos, temperature_K));
}

/// The adsorption potential (6.4) R T ln(f_s / f) [J/mol] at T [K] from the saturation
/// fugacity f_s [Pa] and the reservoir fugacity f [Pa]; negative above saturation.
[[nodiscard]] inline double adsorption_potential_J_per_mol(double temperature_K,
                                                           double saturation_fugacity_Pa,
                                                           double fugacity_Pa) {
    check::positive("temperature_K", temperature_K, "K");
    check::positive("saturation_fugacity_Pa", saturation_fugacity_Pa, "Pa");
    check::positive("fugacity_Pa", fugacity_Pa, "Pa");
    return gas_constant * temperature_K * std::log(saturation_fugacity_Pa / fugacity_Pa);
}

/// The adsorption potential (6.4) [J/mol] of a reservoir at T [K] and pressure P [Pa], both
/// fugacities from Peng-Robinson.
[[nodiscard]] inline double
adsorption_potential_J_per_mol(const PengRobinson& eos, double temperature_K, double pressure_Pa) {
    return adsorption_potential_J_per_mol(temperature_K,
                                          polanyi_saturation_fugacity_Pa(eos, temperature_K),
                                          eos.fugacity_Pa(temperature_K, pressure_Pa));
}

/// Affinity coefficients beta_i = L_ref / L_i [-] from saturation loadings L_i (any one unit,
/// all > 0), the reference being saturation_loadings[reference] (its beta is 1).
[[nodiscard]] inline std::vector<double>
affinity_coefficients(std::span<const double> saturation_loadings, std::size_t reference) {
    check::in_range("reference", static_cast<double>(reference), 0.0,
                    static_cast<double>(saturation_loadings.size()), true);
    std::vector<double> beta;
    beta.reserve(saturation_loadings.size());
    for (const double loading : saturation_loadings)
        beta.push_back(saturation_loadings[reference] /
                       check::positive("saturation_loading", loading, ""));
    return beta;
}

/// One point of a characteristic curve: epsilon / beta [J/mol] and the loading fraction
/// W = L / L_sat [-].
struct CharacteristicPoint {
    double reduced_potential_J_per_mol;
    double saturation_fraction;
};

/// One isotherm point mapped onto the characteristic curve: epsilon [J/mol] (6.4), the affinity
/// coefficient beta [-] and the loading over the saturation loading (same unit, L_sat > 0).
[[nodiscard]] inline CharacteristicPoint characteristic_point(double epsilon_J_per_mol, double beta,
                                                              double loading,
                                                              double saturation_loading) {
    check::positive("beta", beta, "");
    check::non_negative("loading", loading, "");
    check::positive("saturation_loading", saturation_loading, "");
    return {epsilon_J_per_mol / beta, loading / saturation_loading};
}

/// The D-R fit W = W0 exp(-(epsilon / (beta E0))^2): W0 [unit of W] and E0 [J/mol] with their
/// standard errors from the residual scatter of ln W (n - 2 degrees of freedom; zero with two
/// points), and the residual standard deviation of ln W.
struct DubininRadushkevichFit {
    double w0, w0_error;
    double e0_J_per_mol, e0_error_J_per_mol;
    double residual_log_sd;
    [[nodiscard]] double loading(double epsilon_J_per_mol, double beta = 1.0) const {
        const double x = epsilon_J_per_mol / (beta * e0_J_per_mol);
        return w0 * std::exp(-x * x);
    }
};

/// Fits the D-R curve to loadings W [> 0] at adsorption potentials epsilon [J/mol] of one
/// adsorbate of affinity coefficient beta [-] by unweighted linear least squares on
/// ln W vs epsilon^2. Needs at least two distinct |epsilon| and a fitted slope < 0.
[[nodiscard]] inline DubininRadushkevichFit
fit_dubinin_radushkevich(std::span<const double> epsilon_J_per_mol, std::span<const double> loading,
                         double beta = 1.0) {
    check::positive("beta", beta, "");
    if (epsilon_J_per_mol.size() != loading.size())
        throw InvalidParameter("loading count", static_cast<double>(loading.size()),
                               "the epsilon count " + std::to_string(epsilon_J_per_mol.size()));
    const std::size_t n = loading.size();
    check::at_least("point count", static_cast<double>(n), 2.0, "two");
    double sx = 0.0, sy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        sx += epsilon_J_per_mol[i] * epsilon_J_per_mol[i];
        sy += std::log(check::positive("loading", loading[i], ""));
    }
    const double count = static_cast<double>(n), mx = sx / count, my = sy / count;
    double sxx = 0.0, sxy = 0.0, sum_x2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = epsilon_J_per_mol[i] * epsilon_J_per_mol[i];
        sxx += (x - mx) * (x - mx);
        sxy += (x - mx) * (std::log(loading[i]) - my);
        sum_x2 += x * x;
    }
    if (!(sxx > 0.0))
        throw InvalidParameter("epsilon spread", sxx, "at least two distinct |epsilon|");
    const double slope = sxy / sxx, intercept = my - slope * mx;
    if (!(slope < 0.0))
        throw InvalidParameter("D-R slope of ln W vs epsilon^2", slope,
                               "(-inf, 0): loading falling with epsilon");
    double ssr = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = epsilon_J_per_mol[i] * epsilon_J_per_mol[i];
        const double r = std::log(loading[i]) - (intercept + slope * x);
        ssr += r * r;
    }
    const double s2 = n > 2 ? ssr / (count - 2.0) : 0.0;
    const double slope_error = std::sqrt(s2 / sxx);
    const double intercept_error = std::sqrt(s2 * sum_x2 / (count * sxx));
    const double w0 = std::exp(intercept);
    const double e0 = 1.0 / (beta * std::sqrt(-slope));
    // E0 = (beta^2 (-b))^(-1/2): dE0/db = E0 / (2 (-b)).
    return {w0, w0 * intercept_error, e0, e0 * slope_error / (2.0 * -slope), std::sqrt(s2)};
}

} // namespace asperity::thermo
