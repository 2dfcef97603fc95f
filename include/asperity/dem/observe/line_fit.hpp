#pragma once
// Ordinary least-squares straight line y = intercept + slope x, with the standard error of the
// slope and the coefficient of determination R^2 (the linearity of a velocity profile, the
// trend of a time series: velocity_profile.hpp, steady_state.hpp).
#include "asperity/core/error.hpp"

#include <cmath>
#include <cstddef>
#include <span>

namespace asperity::dem::observe {

struct LineFit {
    double slope = 0.0;       ///< [y/x]
    double intercept = 0.0;   ///< [y] at x = 0
    double slope_error = 0.0; ///< standard error of the slope [y/x]; 0 for two points
    /// R^2 = 1 - SS_res / SS_tot [-]; 1 when every y is equal (a flat line fits exactly).
    double r_squared = 1.0;
    std::size_t points = 0;
};

/// The fit of y against x: at least two points, equal lengths, not every x equal.
/// slope = S_xy / S_xx, slope_error = sqrt(SS_res / ((n - 2) S_xx)).
[[nodiscard]] inline LineFit fit_line(std::span<const double> x, std::span<const double> y) {
    if (x.size() != y.size())
        throw InvalidParameter("line fit y count", static_cast<double>(y.size()),
                               "the x count " + std::to_string(x.size()));
    if (x.size() < 2)
        throw InvalidParameter("line fit point count", static_cast<double>(x.size()), "[2, inf)");
    const double n = static_cast<double>(x.size());
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double dx = x[i] - mx, dy = y[i] - my;
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    if (!(sxx > 0.0))
        throw InvalidParameter("line fit spread of x (S_xx)", sxx, "(0, inf): x not all equal");
    LineFit f;
    f.points = x.size();
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    const double residual = std::max(0.0, syy - f.slope * sxy);
    f.r_squared = syy > 0.0 ? 1.0 - residual / syy : 1.0;
    f.slope_error = x.size() > 2 ? std::sqrt(residual / ((n - 2.0) * sxx)) : 0.0;
    return f;
}

} // namespace asperity::dem::observe
