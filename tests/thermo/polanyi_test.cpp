// Polanyi potential (6.4), the pseudo-saturation pressure, affinity coefficients and the D-R fit
// against hand-computed values and synthetic isotherms made here from known W0 and E0.
#include "asperity/thermo/polanyi.hpp"

#include "support/relative.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

using namespace asperity;
using namespace asperity::thermo;
using asperity::testing::relative;

TEST_CASE("Adsorption potential (6.4): R T ln(f_s / f) by hand") {
    // 8.314462618 J/mol/K * 300 K * ln 10
    CHECK(adsorption_potential_J_per_mol(300.0, 1.0e5, 1.0e4) ==
          relative(5743.427304138915, 1e-12));
    CHECK(adsorption_potential_J_per_mol(300.0, 1.0e4, 1.0e5) ==
          relative(-5743.427304138915, 1e-12));
    CHECK(adsorption_potential_J_per_mol(300.0, 2.0e5, 2.0e5) == 0.0);
}

TEST_CASE("Below T_c: epsilon vanishes at the saturation pressure; f ~ P at low pressure") {
    const PengRobinson pentane("pentane");
    const double t = 350.0, p_sat = pentane.saturation_pressure_Pa(t);
    CHECK(polanyi_saturation_pressure_Pa(pentane, t) == p_sat);
    CHECK(std::abs(adsorption_potential_J_per_mol(pentane, t, p_sat)) < 1e-6);
    // At 10 Pa the gas is ideal to ~1e-5, so epsilon = R T ln(f_s / 10 Pa).
    const double f_s = polanyi_saturation_fugacity_Pa(pentane, t);
    CHECK(f_s < p_sat); // phi < 1 at saturation
    CHECK(adsorption_potential_J_per_mol(pentane, t, 10.0) ==
          relative(gas_constant * t * std::log(f_s / 10.0), 1e-5));
}

TEST_CASE("Above T_c: Dubinin's pseudo-saturation P_c (T / T_c)^2, continuous at T_c") {
    const PengRobinson ethane("ethane"); // T_c = 305.4 K, P_c = 4.883865 MPa
    CHECK(polanyi_saturation_pressure_Pa(ethane, 400.0) ==
          relative(4.883865e6 * (400.0 / 305.4) * (400.0 / 305.4), 1e-12));
    // Approaching T_c: from above (Dubinin) P_s -> P_c; from below the Peng-Robinson vapour
    // pressure at 300, 301, 302 K extrapolated quadratically to T_c lands on P_c as well (its
    // critical point is (T_c, P_c) by construction), so P_s is continuous at T_c. (Closer to T_c
    // than ~2 K the bisection of saturation_pressure_Pa is unreliable, hence the extrapolation.)
    const double tc = 305.4, pc = 4.883865e6;
    CHECK(polanyi_saturation_pressure_Pa(ethane, tc) == relative(pc, 1e-12));
    CHECK(polanyi_saturation_pressure_Pa(ethane, tc + 1e-6) == relative(pc, 1e-8));
    const double p0 = polanyi_saturation_pressure_Pa(ethane, 300.0);
    const double p1 = polanyi_saturation_pressure_Pa(ethane, 301.0);
    const double p2 = polanyi_saturation_pressure_Pa(ethane, 302.0);
    const double u = tc - 302.0; // Newton's forward form through (302, 301, 300), steps of -1 K
    const double extrapolated = p2 + u * (p2 - p1) + 0.5 * u * (u + 1.0) * (p2 - 2.0 * p1 + p0);
    MESSAGE("P_s below T_c extrapolated to T_c: " << extrapolated << " Pa (P_c " << pc << ")");
    CHECK(extrapolated == relative(pc, 5e-4));
    // The slopes differ: d ln P_s / d ln T = 2 above, the Clausius-Clapeyron ~6.5 below.
    const double slope_below = std::log(p2 / p0) / std::log(302.0 / 300.0);
    CHECK(slope_below > 5.0);
    // The saturation fugacity follows: f_s(T_c+) is the Peng-Robinson fugacity at (T_c, P_c).
    CHECK(polanyi_saturation_fugacity_Pa(ethane, tc + 1e-6) ==
          relative(ethane.fugacity_Pa(tc, pc), 1e-6));
}

TEST_CASE("Affinity coefficients beta_i = L_ref / L_i reproduce the seed's 0.53, 1, 2.67") {
    const std::array<double, 3> loadings{40.0 / 0.53, 40.0, 40.0 / 2.67}; // ethane, C5, C15
    const std::vector<double> beta = affinity_coefficients(loadings, 1);
    CHECK(beta[0] == relative(0.53, 1e-12));
    CHECK(beta[1] == 1.0);
    CHECK(beta[2] == relative(2.67, 1e-12));
    CHECK_THROWS_AS((void)affinity_coefficients(loadings, 3), InvalidParameter);
    const std::array<double, 2> bad{1.0, 0.0};
    CHECK_THROWS_AS((void)affinity_coefficients(bad, 0), InvalidParameter);
}

TEST_CASE("Characteristic curve: two adsorbates on one D-R curve collapse") {
    const double w0 = 0.95, e0 = 6000.0;
    const std::array<double, 2> beta{0.53, 2.67}, saturation{30.0, 6.0};
    for (const double x : {500.0, 3000.0, 9000.0}) {
        std::array<CharacteristicPoint, 2> p{};
        for (std::size_t i = 0; i < 2; ++i) {
            const double epsilon = beta[i] * x;
            const double loading = saturation[i] * w0 * std::exp(-(x / e0) * (x / e0));
            p[i] = characteristic_point(epsilon, beta[i], loading, saturation[i]);
        }
        CHECK(p[0].reduced_potential_J_per_mol == relative(x, 1e-12));
        CHECK(p[1].reduced_potential_J_per_mol == relative(x, 1e-12));
        CHECK(p[0].saturation_fraction == relative(p[1].saturation_fraction, 1e-12));
    }
    CHECK_THROWS_AS((void)characteristic_point(1.0, 0.0, 1.0, 1.0), InvalidParameter);
    CHECK_THROWS_AS((void)characteristic_point(1.0, 1.0, 1.0, 0.0), InvalidParameter);
}

TEST_CASE("D-R fit recovers W0 and E0 from an exact synthetic isotherm") {
    const double w0 = 12.5, e0 = 8000.0, beta = 1.7;
    std::vector<double> epsilon, loading;
    for (double e = 1000.0; e <= 15000.0; e += 1000.0) {
        epsilon.push_back(e);
        loading.push_back(w0 * std::exp(-std::pow(e / (beta * e0), 2)));
    }
    const DubininRadushkevichFit fit = fit_dubinin_radushkevich(epsilon, loading, beta);
    CHECK(fit.w0 == relative(w0, 1e-10));
    CHECK(fit.e0_J_per_mol == relative(e0, 1e-10));
    CHECK(fit.w0_error < 1e-8);
    CHECK(fit.e0_error_J_per_mol < 1e-6);
    CHECK(fit.loading(5000.0, beta) ==
          relative(w0 * std::exp(-std::pow(5000.0 / (beta * e0), 2)), 1e-10));
    // The same loadings read with beta 1 % off give E0 1 % off (E0 beta is what the data fix).
    CHECK(fit_dubinin_radushkevich(epsilon, loading, beta * 1.01).e0_J_per_mol ==
          relative(e0 / 1.01, 1e-10));
}

TEST_CASE("D-R fit with scatter: estimates within their errors, errors from an explicit formula") {
    const double w0 = 3.0, e0 = 5000.0;
    std::vector<double> epsilon, loading, x;
    const std::array<double, 4> noise{0.02, -0.015, -0.01, 0.025}; // in ln W
    for (int i = 0; i < 12; ++i) {
        const double e = 500.0 + 800.0 * i;
        epsilon.push_back(e);
        x.push_back(e * e);
        loading.push_back(w0 * std::exp(-std::pow(e / e0, 2) + noise[i % 4]));
    }
    const DubininRadushkevichFit fit = fit_dubinin_radushkevich(epsilon, loading);
    // Independent least squares by the normal equations.
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double y = std::log(loading[i]);
        n += 1;
        sx += x[i];
        sy += y;
        sxx += x[i] * x[i];
        sxy += x[i] * y;
    }
    const double det = n * sxx - sx * sx;
    const double b = (n * sxy - sx * sy) / det, a = (sy * sxx - sx * sxy) / det;
    double ssr = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        ssr += std::pow(std::log(loading[i]) - a - b * x[i], 2);
    const double s2 = ssr / (n - 2);
    CHECK(fit.w0 == relative(std::exp(a), 1e-9));
    CHECK(fit.e0_J_per_mol == relative(1.0 / std::sqrt(-b), 1e-9));
    CHECK(fit.w0_error == relative(std::exp(a) * std::sqrt(s2 * sxx / det), 1e-6));
    CHECK(fit.e0_error_J_per_mol ==
          relative(0.5 * std::pow(-b, -1.5) * std::sqrt(s2 * n / det), 1e-6));
    CHECK(std::abs(fit.w0 - w0) < 3.0 * fit.w0_error);
    CHECK(std::abs(fit.e0_J_per_mol - e0) < 3.0 * fit.e0_error_J_per_mol);
    CHECK(fit.residual_log_sd == doctest::Approx(std::sqrt(s2)).epsilon(1e-9));
}

TEST_CASE("D-R fit refuses what it cannot fit") {
    const std::vector<double> e{1000.0, 2000.0}, w{1.0, 0.5}, rising{0.5, 1.0}, zero{1.0, 0.0};
    CHECK_NOTHROW((void)fit_dubinin_radushkevich(e, w));
    CHECK_THROWS_AS((void)fit_dubinin_radushkevich(e, rising), InvalidParameter);
    CHECK_THROWS_AS((void)fit_dubinin_radushkevich(e, zero), InvalidParameter);
    CHECK_THROWS_AS((void)fit_dubinin_radushkevich(std::vector<double>{1000.0, -1000.0}, w),
                    InvalidParameter);
    CHECK_THROWS_AS((void)fit_dubinin_radushkevich(std::vector<double>{1000.0}, w),
                    InvalidParameter);
    CHECK_THROWS_AS((void)fit_dubinin_radushkevich(e, w, 0.0), InvalidParameter);
}
