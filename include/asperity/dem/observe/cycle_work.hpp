#pragma once
// Work per cycle of a periodic drive: the area of the force-displacement loop, W = closed
// integral F dx over each period (ch. 4 §IV.C, Fig 4.9: the energy the piston's powder
// dissipates per cycle). F is the force the driver applies to the medium (for the piston: minus
// the medium's force on the disc), x the driver's displacement along F; W > 0 when the medium
// takes energy from the driver.
//
// Quadrature: the trapezoid rule over the sampled (x, F) points, sum (F_k + F_k+1)/2 (x_k+1 -
// x_k). Over a closed cycle this is exactly the area of the polygon through the samples (the
// shoelace formula), so a loop sampled at N points per period has a relative error O((2 pi /
// N)^2 / 6) for a smooth loop (an ellipse: 1 - sin(2 pi/N) / (2 pi/N)). Cycles are cut at t =
// t0 + k T: a sample interval that straddles a boundary is split there with x and F linear in t.
// The first `discard` cycles (the transient) are left out of mean() and spread().
//
//   observe::CycleWork work(period, 2);
//   per sample: work.add(t, x, F);   work.completed() counts finished cycles
//   work.mean(), work.spread(), work.cycles()
#include "asperity/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace asperity::dem::observe {

/// Trapezoid sum of F dx over the samples in order (the polygon's signed area when the first
/// and last points coincide) [J for N and m]. x and f: same length.
[[nodiscard]] inline double loop_work(std::span<const double> x, std::span<const double> f) {
    if (x.size() != f.size())
        throw InvalidParameter("loop_work force samples", static_cast<double>(f.size()),
                               "as many as the displacement samples (" + std::to_string(x.size()) +
                                   ")");
    double w = 0.0;
    for (std::size_t k = 1; k < x.size(); ++k)
        w += 0.5 * (f[k - 1] + f[k]) * (x[k] - x[k - 1]);
    return w;
}

class CycleWork {
public:
    /// period T [s] > 0; discard: leading cycles left out of the statistics; start t0 [s] of
    /// the first cycle.
    explicit CycleWork(double period, std::size_t discard = 0, double start = 0.0)
        : period_(check::positive("cycle period", period, "s")),
          start_(check::finite("cycle start", start)), discard_(discard) {}

    /// One sample: time t [s] (increasing), displacement x [m], force F [N].
    void add(double t, double x, double f) {
        check::finite("cycle sample time", t);
        if (!have_) {
            if (t < start_)
                return;
            have_ = true;
            cycle_end_ = start_ + period_;
        } else {
            if (!(t > t_))
                throw InvalidParameter("cycle sample time", t,
                                       "(" + std::to_string(t_) + ", inf) s: after the last");
            while (t >= cycle_end_) { // split at the boundary, linear in t
                const double s = (cycle_end_ - t_) / (t - t_);
                const double xb = x_ + s * (x - x_), fb = f_ + s * (f - f_);
                current_ += 0.5 * (f_ + fb) * (xb - x_);
                work_.push_back(current_);
                current_ = 0.0;
                t_ = cycle_end_;
                x_ = xb;
                f_ = fb;
                cycle_end_ = start_ + static_cast<double>(work_.size() + 1) * period_;
            }
            current_ += 0.5 * (f_ + f) * (x - x_);
        }
        t_ = t;
        x_ = x;
        f_ = f;
    }

    /// Finished cycles so far, the discarded ones included.
    [[nodiscard]] std::size_t completed() const noexcept { return work_.size(); }
    /// Work of every finished cycle [J], in order.
    [[nodiscard]] const std::vector<double>& per_cycle() const noexcept { return work_; }
    /// The kept cycles (finished, after the discarded ones).
    [[nodiscard]] std::span<const double> cycles() const noexcept {
        const std::size_t skip = std::min(discard_, work_.size());
        return std::span<const double>(work_).subspan(skip);
    }
    /// Mean work per kept cycle [J]; NaN without kept cycles.
    [[nodiscard]] double mean() const noexcept {
        const auto c = cycles();
        if (c.empty())
            return std::nan("");
        double s = 0.0;
        for (double w : c)
            s += w;
        return s / static_cast<double>(c.size());
    }
    /// Cycle-to-cycle spread [J]: the sample standard deviation of the kept cycles' work; NaN
    /// with fewer than two.
    [[nodiscard]] double spread() const noexcept {
        const auto c = cycles();
        if (c.size() < 2)
            return std::nan("");
        const double m = mean();
        double s = 0.0;
        for (double w : c)
            s += (w - m) * (w - m);
        return std::sqrt(s / static_cast<double>(c.size() - 1));
    }
    /// Start time [s] of cycle k (k = completed() is the one running).
    [[nodiscard]] double cycle_start(std::size_t k) const noexcept {
        return start_ + static_cast<double>(k) * period_;
    }
    [[nodiscard]] double period() const noexcept { return period_; }
    [[nodiscard]] std::size_t discarded() const noexcept { return discard_; }

    /// Checkpoint state: (have, t, x, F, current work, completed cycles' work...).
    [[nodiscard]] std::vector<double> checkpoint_state() const {
        std::vector<double> out{have_ ? 1.0 : 0.0, t_, x_, f_, current_, cycle_end_};
        out.insert(out.end(), work_.begin(), work_.end());
        return out;
    }
    void restore_checkpoint_state(std::span<const double> state) {
        if (state.size() < 6)
            throw InvalidParameter("cycle work checkpoint size", static_cast<double>(state.size()),
                                   "[6, inf) numbers");
        have_ = state[0] != 0.0;
        t_ = state[1];
        x_ = state[2];
        f_ = state[3];
        current_ = state[4];
        cycle_end_ = state[5];
        work_.assign(state.begin() + 6, state.end());
    }

private:
    double period_, start_;
    std::size_t discard_;
    bool have_ = false;
    double t_ = 0.0, x_ = 0.0, f_ = 0.0, current_ = 0.0, cycle_end_ = 0.0;
    std::vector<double> work_;
};

} // namespace asperity::dem::observe
