#pragma once
// The solvation pressure P_s (5.1) as a function of the wall gap h (chapter 5 §IV, Fig 5.2):
// where a curve sampled at gaps h_i with errors crosses a level, by linear interpolation between
// neighbouring points. A zero of P_s is a mechanical equilibrium of the unloaded gap; it is
// stable when dP_s/dh < 0 there (a wider gap is pulled back, a narrower one pushed open).
// Under a load P_load [Pa] the gap squeezed from a wide start settles where P_s(h) = P_load on
// a stable branch, the widest such crossing (the seed's 250 MPa gives about 11 Å for pentane at
// 300 K and 200 kPa). The normalised gap (h - sigma_C) / sigma_CH2 counts the alkane layers the
// gap holds (Fig 5.2 right).
#include "asperity/core/error.hpp"

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace asperity::mc::analysis {

/// Wall carbon diameter sigma_C [Å] (chapter 5 §IV; with sigma_CH2 it gives Table 6.1's
/// C-CH2 3.70 Å by the Lorentz rule).
inline constexpr double carbon_sigma_A = 3.474;
/// CH2 diameter sigma_CH2 [Å] (Table 6.1).
inline constexpr double ch2_sigma_A = 3.93;

/// The normalised gap (h - sigma_C) / sigma_CH2 [-] of a gap h [Å] (Fig 5.2 right).
[[nodiscard]] inline double normalised_gap(double gap_A, double carbon_A = carbon_sigma_A,
                                           double ch2_A = ch2_sigma_A) {
    check::finite("gap_A", gap_A);
    check::positive("carbon_A", carbon_A, "Å");
    return (gap_A - carbon_A) / check::positive("ch2_A", ch2_A, "Å");
}

/// One sampled point of the curve: gap h [Å], solvation pressure P_s [Pa] (5.1) and its
/// standard error [Pa] (>= 0).
struct SolvationSample {
    double gap_A;
    double pressure_Pa;
    double error_Pa = 0.0;
};

/// Where the curve crosses a level: the gap [Å] with its standard error propagated from the
/// two neighbouring points' errors, the slope dP_s/dh [Pa/Å] of the segment, whether the
/// crossing is stable (slope < 0), and whether it is resolved: both neighbours lie more than
/// two standard errors from the level (otherwise noise may have made or moved it).
struct SolvationCrossing {
    double gap_A;
    double gap_error_A;
    double slope_Pa_per_A;
    bool stable;
    bool resolved;
};

namespace detail {
inline void check_solvation_curve(std::span<const SolvationSample> curve) {
    check::at_least("solvation curve point count", static_cast<double>(curve.size()), 2.0, "two");
    for (std::size_t i = 0; i < curve.size(); ++i) {
        const std::string at = " of point " + std::to_string(i);
        check::finite("gap_A" + at, curve[i].gap_A);
        check::finite("pressure_Pa" + at, curve[i].pressure_Pa);
        check::non_negative("error_Pa" + at, curve[i].error_Pa, "Pa");
        if (i > 0 && !(curve[i].gap_A > curve[i - 1].gap_A))
            throw InvalidParameter("gap_A" + at, curve[i].gap_A,
                                   "above the previous gap " + std::to_string(curve[i - 1].gap_A) +
                                       " Å (gaps strictly increasing)");
    }
}
} // namespace detail

/// Every crossing of P_s(h) = level_Pa, in increasing gap. Gaps must increase strictly. A
/// segment crosses when its end values lie strictly on opposite sides of the level; a point
/// exactly on the level is a crossing itself (slope from its neighbours, error 0).
[[nodiscard]] inline std::vector<SolvationCrossing>
solvation_crossings(std::span<const SolvationSample> curve, double level_Pa = 0.0) {
    detail::check_solvation_curve(curve);
    check::finite("level_Pa", level_Pa);
    std::vector<SolvationCrossing> out;
    const auto value = [&](std::size_t i) { return curve[i].pressure_Pa - level_Pa; };
    for (std::size_t i = 0; i < curve.size(); ++i) {
        if (value(i) == 0.0) {
            const std::size_t lo = i > 0 ? i - 1 : i, hi = i + 1 < curve.size() ? i + 1 : i;
            const double slope = (curve[hi].pressure_Pa - curve[lo].pressure_Pa) /
                                 (curve[hi].gap_A - curve[lo].gap_A);
            out.push_back({curve[i].gap_A, 0.0, slope, slope < 0.0, curve[i].error_Pa == 0.0});
        }
        if (i + 1 == curve.size())
            break;
        const double p1 = value(i), p2 = value(i + 1);
        if (!(p1 * p2 < 0.0))
            continue;
        const double h1 = curve[i].gap_A, h2 = curve[i + 1].gap_A, dp = p2 - p1;
        // h0 = (h1 p2 - h2 p1) / (p2 - p1); dh0/dp1 = -p2 (h2 - h1) / dp^2, dh0/dp2 = p1 (h2 -
        // h1) / dp^2.
        const double h0 = (h1 * p2 - h2 * p1) / dp;
        const double e1 = curve[i].error_Pa, e2 = curve[i + 1].error_Pa;
        const double error = (h2 - h1) / (dp * dp) * std::hypot(p2 * e1, p1 * e2);
        const double slope = dp / (h2 - h1);
        const bool resolved = std::abs(p1) > 2.0 * e1 && std::abs(p2) > 2.0 * e2;
        out.push_back({h0, error, slope, slope < 0.0, resolved});
    }
    return out;
}

/// The zeros of P_s: the unloaded equilibrium gaps, stable where dP_s/dh < 0.
[[nodiscard]] inline std::vector<SolvationCrossing>
solvation_zero_crossings(std::span<const SolvationSample> curve) {
    return solvation_crossings(curve, 0.0);
}

/// The gap a load P_load [Pa] squeezes a wide lubricated gap to: the widest stable crossing of
/// P_s(h) = P_load; none when the sampled curve has no stable crossing of that level.
[[nodiscard]] inline std::optional<SolvationCrossing>
equilibrium_gap_under_load(std::span<const SolvationSample> curve, double load_Pa) {
    const std::vector<SolvationCrossing> crossings = solvation_crossings(curve, load_Pa);
    for (auto c = crossings.rbegin(); c != crossings.rend(); ++c)
        if (c->stable)
            return *c;
    return std::nullopt;
}

} // namespace asperity::mc::analysis
