#pragma once
// Steady state of a time series over a window: no trend. The window's samples are cut into B
// equal consecutive blocks (the first n mod B samples are left out); the block means m_k give
// the mean and its block standard error sd(m_k) / sqrt(B), and a straight line through
// (k, m_k) gives the drift over the window, B x slope, with its error B x (standard error of
// the slope). The window is steady when |drift| <= threshold x drift error. Blocks long
// compared with the series' correlation time make the block means nearly independent, so with
// B = 10 and threshold 3 a series without a trend is called unsteady with probability ~2 % (the
// two-sided tail of Student's t with B - 2 = 8 degrees of freedom beyond 3). The seed averages
// the shear stress "after it has stabilized (once there is no longtime trend either up or
// down)" (ch. 4 §IV.A); ch. 3 §VI reports such averages without naming its criterion.
#include "asperity/core/error.hpp"
#include "asperity/dem/observe/line_fit.hpp"

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace asperity::dem::observe {

struct SteadyWindow {
    double mean = 0.0;        ///< mean of the block means [unit of the series]
    double mean_error = 0.0;  ///< block standard error of the mean [unit of the series]
    double drift = 0.0;       ///< trend over the window: B x slope of the block means
    double drift_error = 0.0; ///< its standard error
    std::size_t blocks = 0;   ///< B
    std::size_t samples = 0;  ///< samples used (B x block length)
    bool steady = false;      ///< |drift| <= threshold x drift_error
};

/// Analyses `series` (equally spaced samples of one window) in `blocks` blocks (>= 4, at most
/// the sample count) with `threshold` (> 0) standard errors allowed for the drift.
[[nodiscard]] inline SteadyWindow steady_window(std::span<const double> series,
                                                std::size_t blocks = 10, double threshold = 3.0) {
    check::at_least("steady-state blocks", static_cast<double>(blocks), 4.0, "4");
    check::positive("steady-state threshold", threshold, "standard errors");
    if (series.size() < blocks)
        throw InvalidParameter("steady-state sample count", static_cast<double>(series.size()),
                               "[" + std::to_string(blocks) + ", inf): at least one per block");
    const std::size_t length = series.size() / blocks;
    const std::size_t skip = series.size() - length * blocks;
    std::vector<double> index(blocks), means(blocks, 0.0);
    for (std::size_t k = 0; k < blocks; ++k) {
        index[k] = static_cast<double>(k);
        for (std::size_t i = 0; i < length; ++i)
            means[k] += series[skip + k * length + i];
        means[k] /= static_cast<double>(length);
    }
    SteadyWindow w;
    w.blocks = blocks;
    w.samples = blocks * length;
    const double b = static_cast<double>(blocks);
    for (const double m : means)
        w.mean += m;
    w.mean /= b;
    double spread = 0.0;
    for (const double m : means)
        spread += (m - w.mean) * (m - w.mean);
    w.mean_error = std::sqrt(spread / (b - 1.0) / b);
    const LineFit trend = fit_line(index, means);
    w.drift = b * trend.slope;
    w.drift_error = b * trend.slope_error;
    w.steady = std::abs(w.drift) <= threshold * w.drift_error;
    return w;
}

} // namespace asperity::dem::observe
