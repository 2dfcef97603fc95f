#pragma once
// Peng-Robinson equation of state, 1976 form (Peng & Robinson, Ind. Eng. Chem. Fundam. 15 (1976)
// 59), used for the reservoir fugacity of chapter 5 §III / chapter 6 §III:
//   P = R T / (v - b) - a(T) / (v^2 + 2 b v - b^2),
//   a = Omega_a R^2 Tc^2 / Pc * [1 + kappa (1 - sqrt(T / Tc))]^2,   b = Omega_b R Tc / Pc,
//   kappa = 0.37464 + 1.54226 omega - 0.26992 omega^2 (the 1976 form for every omega, not the
//   1978 correction for omega > 0.49),
//   ln phi = Z - 1 - ln(Z - B) - A / (2 sqrt2 B) ln[(Z + (1 + sqrt2) B) / (Z + (1 - sqrt2) B)],
// with A = a P / (R T)^2, B = b P / (R T). Where the cubic in Z has three roots the one with the
// lower Gibbs energy (lower ln phi at the same T and P) is the stable phase.
#include "asperity/core/error.hpp"
#include "asperity/core/number_text.hpp"
#include "asperity/thermo/critical_constants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string_view>

namespace asperity::thermo {

inline constexpr double gas_constant = 8.314462618; ///< R [J mol^-1 K^-1]

enum class Phase { vapor, liquid, supercritical };

inline std::string_view to_string(Phase phase) {
    switch (phase) {
    case Phase::vapor:
        return "vapor";
    case Phase::liquid:
        return "liquid";
    default:
        return "supercritical";
    }
}

/// The stable Peng-Robinson state at (T, P).
struct PengRobinsonState {
    double compressibility;      ///< Z = P v / (R T) [-]
    double fugacity_coefficient; ///< phi = f / P [-]
    double fugacity_Pa;          ///< f [Pa]
    Phase phase;
};

class PengRobinson {
public:
    static constexpr double omega_a = 0.45724;
    static constexpr double omega_b = 0.07780;

    explicit PengRobinson(const CriticalConstants& species) : species_(species) {
        check::positive("critical_temperature_K", species.critical_temperature_K, "K");
        check::positive("critical_pressure_Pa", species.critical_pressure_Pa, "Pa");
        check::in_range("acentric_factor", species.acentric_factor, -0.5, 2.0);
        const double omega = species.acentric_factor;
        kappa_ = 0.37464 + 1.54226 * omega - 0.26992 * omega * omega;
    }
    explicit PengRobinson(std::string_view species_name)
        : PengRobinson(critical_constants(species_name)) {}

    [[nodiscard]] const CriticalConstants& species() const noexcept { return species_; }

    /// a(T) [Pa m^6 mol^-2].
    [[nodiscard]] double attraction(double temperature_K) const {
        const double tc = species_.critical_temperature_K;
        const double alpha_root = 1.0 + kappa_ * (1.0 - std::sqrt(temperature_K / tc));
        return omega_a * gas_constant * gas_constant * tc * tc / species_.critical_pressure_Pa *
               alpha_root * alpha_root;
    }
    /// b [m^3 mol^-1].
    [[nodiscard]] double covolume() const noexcept {
        return omega_b * gas_constant * species_.critical_temperature_K /
               species_.critical_pressure_Pa;
    }
    /// P(T, v) [Pa] for a molar volume v [m^3 mol^-1].
    [[nodiscard]] double pressure_Pa(double temperature_K, double molar_volume) const {
        const double b = covolume();
        return gas_constant * temperature_K / (molar_volume - b) -
               attraction(temperature_K) /
                   (molar_volume * molar_volume + 2.0 * b * molar_volume - b * b);
    }

    /// The stable state at T [K], P [Pa]; throws InvalidParameter for T <= 0 or P <= 0, and for a
    /// pressure so high that Z or phi is not finite.
    [[nodiscard]] PengRobinsonState state(double temperature_K, double pressure_Pa) const {
        check::positive("temperature_K", temperature_K, "K");
        check::positive("pressure_Pa", pressure_Pa, "Pa");
        const Roots r = roots(temperature_K, pressure_Pa);
        double z = r.z[0];
        double ln_phi = log_phi(z, r.a, r.b);
        for (int i = 1; i < r.count; ++i) {
            const double candidate = log_phi(r.z[i], r.a, r.b);
            if (candidate < ln_phi) {
                ln_phi = candidate;
                z = r.z[i];
            }
        }
        const double phi = std::exp(ln_phi);
        if (!(std::isfinite(z) && z > 0.0 && std::isfinite(phi) && phi > 0.0))
            throw InvalidParameter("pressure_Pa", pressure_Pa,
                                   "a state whose Peng-Robinson compressibility and fugacity "
                                   "coefficient are finite and positive (at " +
                                       number_text(temperature_K) + " K)");
        return {z, phi, phi * pressure_Pa, phase(temperature_K, pressure_Pa, r, z)};
    }
    [[nodiscard]] double fugacity_coefficient(double temperature_K, double pressure_Pa) const {
        return state(temperature_K, pressure_Pa).fugacity_coefficient;
    }
    [[nodiscard]] double fugacity_Pa(double temperature_K, double pressure_Pa) const {
        return state(temperature_K, pressure_Pa).fugacity_Pa;
    }

    /// Vapour pressure [Pa] at T < Tc: the pressure where liquid and vapour roots have equal
    /// fugacity. d(ln phi_L - ln phi_V)/d ln P = Z_L - Z_V < 0, so bisection in ln P converges.
    [[nodiscard]] double saturation_pressure_Pa(double temperature_K) const {
        check::in_range("temperature_K", temperature_K, 1e-300, species_.critical_temperature_K,
                        true);
        double lo = std::log(1e-30), hi = std::log(species_.critical_pressure_Pa);
        for (int iteration = 0; iteration < 200 && hi - lo > 1e-15; ++iteration) {
            const double mid = 0.5 * (lo + hi);
            (liquid_minus_vapor_log_phi(temperature_K, std::exp(mid)) > 0.0 ? lo : hi) = mid;
        }
        return std::exp(0.5 * (lo + hi));
    }

private:
    struct Roots {
        std::array<double, 3> z{}; ///< ascending, all > B
        int count = 0;
        double a = 0.0, b = 0.0; ///< dimensionless A and B
        bool vapor_like = false; ///< with one root: it lies right of the cubic's inflection
    };

    [[nodiscard]] static double log_phi(double z, double a, double b) {
        constexpr double root2 = std::numbers::sqrt2;
        return z - 1.0 - std::log(z - b) -
               a / (2.0 * root2 * b) * std::log((z + (1.0 + root2) * b) / (z + (1.0 - root2) * b));
    }

    // Z^3 - (1 - B) Z^2 + (A - 3B^2 - 2B) Z - (AB - B^2 - B^3) = 0, solved by the trigonometric /
    // Cardano formulas and polished by Newton steps.
    [[nodiscard]] Roots roots(double temperature_K, double pressure_Pa) const {
        Roots r;
        const double rt = gas_constant * temperature_K;
        r.a = attraction(temperature_K) * pressure_Pa / (rt * rt);
        r.b = covolume() * pressure_Pa / rt;
        const double c2 = -(1.0 - r.b);
        const double c1 = r.a - 3.0 * r.b * r.b - 2.0 * r.b;
        const double c0 = -(r.a * r.b - r.b * r.b - r.b * r.b * r.b);
        const auto f = [&](double z) { return ((z + c2) * z + c1) * z + c0; };
        const auto df = [&](double z) { return (3.0 * z + 2.0 * c2) * z + c1; };
        const double p = c1 - c2 * c2 / 3.0;
        const double q = 2.0 * c2 * c2 * c2 / 27.0 - c2 * c1 / 3.0 + c0;
        const double shift = -c2 / 3.0;
        const double disc = q * q / 4.0 + p * p * p / 27.0;
        std::array<double, 3> z{};
        int n = 0;
        if (disc > 0.0) {
            const double s = std::sqrt(disc);
            z[n++] = std::cbrt(-q / 2.0 + s) + std::cbrt(-q / 2.0 - s) + shift;
        } else {
            const double m = 2.0 * std::sqrt(-p / 3.0);
            const double theta = std::acos(std::clamp(3.0 * q / (p * m), -1.0, 1.0)) / 3.0;
            for (int k = 0; k < 3; ++k)
                z[n++] = m * std::cos(theta - 2.0 * std::numbers::pi * k / 3.0) + shift;
        }
        for (int i = 0; i < n; ++i)
            for (int step = 0; step < 4; ++step) {
                const double slope = df(z[i]);
                if (slope != 0.0)
                    z[i] -= f(z[i]) / slope;
            }
        std::sort(z.begin(), z.begin() + n);
        for (int i = 0; i < n; ++i)
            if (z[i] > r.b && (r.count == 0 || z[i] - r.z[r.count - 1] > 1e-12 * z[i]))
                r.z[r.count++] = z[i];
        if (r.count == 0)
            throw SimulationUnstable("asperity: Peng-Robinson cubic has no root above B");
        // A lone root right of the cubic's inflection point -c2/3 is on its vapour branch (past
        // the local minimum when the cubic has extrema; near Tc it may have none).
        r.vapor_like = r.z[0] > shift;
        return r;
    }

    [[nodiscard]] double liquid_minus_vapor_log_phi(double temperature_K,
                                                    double pressure_Pa) const {
        const Roots r = roots(temperature_K, pressure_Pa);
        if (r.count == 1)
            return r.vapor_like ? 1.0 : -1.0; // only a vapour root: P below saturation
        return log_phi(r.z[0], r.a, r.b) - log_phi(r.z[r.count - 1], r.a, r.b);
    }

    // With three roots the stable one names the phase; with one root below Tc (near or above
    // Pc the cubic's shape cannot tell) the saturation pressure does.
    [[nodiscard]] Phase phase(double temperature_K, double pressure_Pa, const Roots& r,
                              double z) const {
        if (temperature_K >= species_.critical_temperature_K)
            return Phase::supercritical;
        if (r.count > 1)
            return z == r.z[r.count - 1] ? Phase::vapor : Phase::liquid;
        return pressure_Pa < saturation_pressure_Pa(temperature_K) ? Phase::vapor : Phase::liquid;
    }

    CriticalConstants species_;
    double kappa_ = 0.0;
};

} // namespace asperity::thermo
