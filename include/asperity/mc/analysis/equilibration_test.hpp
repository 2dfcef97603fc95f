#pragma once
// The equilibration test of an isotherm point (chapter 6 §III: each point starts from the
// previous point's final configuration, so it must be checked to have relaxed): the averaging
// window (a point's production run) is split into halves, and the point counts as equilibrated
// when the halves' means agree within their combined block errors,
//     z = |m_2 - m_1| / sqrt(e_1^2 + e_2^2) <= z_max    (default z_max = 3),
// where e_i is the standard error of half i from stats::BlockAverage, i.e. with the statistical
// inefficiency of the series estimated, never from a fixed block count. A stationary series
// fails with probability ~ 0.3 % at z_max = 3 (two-sided normal tail); a drift of the loading
// comparable to a few errors of the mean is caught. Both halves constant and equal (an empty or
// a jammed pore) pass with z = 0; constant but different halves fail with z = inf.
#include "asperity/core/error.hpp"
#include "asperity/mc/stats/block_average.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace asperity::mc::analysis {

/// The default drift threshold z_max (in combined standard errors).
inline constexpr double default_drift_z = 3.0;

/// The outcome of the drift test between the two halves of a window.
struct DriftTest {
    double first_mean = 0.0, second_mean = 0.0;   ///< means of the halves [sample unit]
    double first_error = 0.0, second_error = 0.0; ///< their block standard errors
    double z = 0.0;            ///< |m_2 - m_1| / sqrt(e_1^2 + e_2^2) (0 or inf when e = 0)
    bool equilibrated = false; ///< z <= z_max
};

/// The drift test of two halves (see the file comment).
[[nodiscard]] inline DriftTest drift_between(const stats::BlockAverage& first,
                                             const stats::BlockAverage& second,
                                             double z_max = default_drift_z) {
    check::positive("z_max", z_max);
    DriftTest t;
    t.first_mean = first.mean();
    t.second_mean = second.mean();
    t.first_error = first.error();
    t.second_error = second.error();
    const double difference = std::abs(t.second_mean - t.first_mean);
    const double error = std::hypot(t.first_error, t.second_error);
    t.z = error > 0.0         ? difference / error
          : difference == 0.0 ? 0.0
                              : std::numeric_limits<double>::infinity();
    t.equilibrated = t.z <= z_max;
    return t;
}

/// The drift test of a whole series split into halves (the first floor(n/2) samples, the rest).
[[nodiscard]] inline DriftTest drift_test(std::span<const double> series,
                                          double z_max = default_drift_z) {
    stats::BlockAverage first, second;
    for (std::size_t i = 0; i < series.size(); ++i)
        (i < series.size() / 2 ? first : second).add(series[i]);
    return drift_between(first, second, z_max);
}

/// A window of `length` samples (a point's production run): the mean and error of all of it,
/// and the drift test of its halves, in O(1) memory.
class WindowAverage {
public:
    explicit WindowAverage(std::uint64_t length) : length_(length) {
        if (length < 2)
            throw InvalidParameter("window length", static_cast<double>(length), "[2, inf)");
    }

    /// Adds the next sample; a full window refuses more.
    void add(double x) {
        if (whole_.count() >= length_)
            throw InvalidParameter("samples in the window", static_cast<double>(length_ + 1),
                                   "[0, window length]");
        (whole_.count() < length_ / 2 ? first_ : second_).add(x);
        whole_.add(x);
    }
    [[nodiscard]] std::uint64_t length() const noexcept { return length_; }
    [[nodiscard]] bool full() const noexcept { return whole_.count() == length_; }
    /// Mean and error (statistical inefficiency included) of every sample added.
    [[nodiscard]] const stats::BlockAverage& whole() const noexcept { return whole_; }
    [[nodiscard]] DriftTest drift(double z_max = default_drift_z) const {
        return drift_between(first_, second_, z_max);
    }

private:
    std::uint64_t length_;
    stats::BlockAverage whole_, first_, second_;
};

} // namespace asperity::mc::analysis
