#pragma once
// Periodic boundaries on any subset of the axes:
//   Periodic<Axis::x, Axis::y> box(lo, hi);   // periodic in x and y, open in z
//   Open                                      // = Periodic<>, no periodic axis
// The box [lo, hi) is the period on periodic axes; on an open axis with hi > lo it is the
// region free particles must stay in (SimulationConfig::lost_particles). Minimum image assumes
// |d| < 1.5 L on each periodic axis, which holds because the Simulation wraps positions into the
// box every step and requires L >= 2 x the largest neighbour cut-off (one image per pair).
#include "asperity/core/error.hpp"
#include "asperity/core/vector.hpp"
#include "asperity/dem/boundary/concepts.hpp"

#include <cmath>

namespace asperity::dem {

enum class Axis : int { x = 0, y = 1, z = 2 };

template <Axis... Periodic_axes>
class Periodic {
public:
    /// An open (non-periodic) boundary needs no box.
    Periodic() requires(sizeof...(Periodic_axes) == 0)
        : lo_(Vec3::Zero()), hi_(Vec3::Zero()), length_(Vec3::Zero()), half_(Vec3::Zero()) {}

    /// Box [lo, hi) [m]; hi - lo must be positive on every periodic axis.
    Periodic(const Vec3& lo, const Vec3& hi)
        : lo_(lo), hi_(hi), length_(hi - lo), half_(0.5 * (hi - lo)) {
        for (int a = 0; a < 3; ++a)
            if (is_periodic(a))
                check::positive(axis_name(a), length_[a], "m (box length hi - lo)");
    }

    [[nodiscard]] static constexpr bool is_periodic(int axis) noexcept {
        return ((static_cast<int>(Periodic_axes) == axis) || ...);
    }
    [[nodiscard]] const Vec3& lo() const noexcept { return lo_; }
    [[nodiscard]] const Vec3& hi() const noexcept { return hi_; }
    /// hi - lo [m].
    [[nodiscard]] const Vec3& length() const noexcept { return length_; }

    [[nodiscard]] Vec3 minimum_image(Vec3 d) const noexcept {
        ((reduce(d, static_cast<int>(Periodic_axes))), ...);
        return d;
    }

    /// True when x lies closer than `margin` [m] to a periodic face: only then can a partner
    /// within `margin` be seen through the face (elsewhere x_i - x_j is already the nearest
    /// image, because positions are wrapped into the box).
    [[nodiscard]] bool near_face(const Vec3& x, double margin) const noexcept {
        return (
            (x[static_cast<int>(Periodic_axes)] < lo_[static_cast<int>(Periodic_axes)] + margin ||
             x[static_cast<int>(Periodic_axes)] >= hi_[static_cast<int>(Periodic_axes)] - margin) ||
            ...);
    }

    bool wrap(Vec3& x) const noexcept {
        bool moved = false;
        ((moved |= wrap_axis(x, static_cast<int>(Periodic_axes))), ...);
        return moved;
    }

private:
    static constexpr const char* axis_name(int a) noexcept {
        return a == 0 ? "box length x" : a == 1 ? "box length y" : "box length z";
    }
    // Branch-free: pairs near a face are as fast as the others (no mispredictions).
    void reduce(Vec3& d, int a) const noexcept {
        const double shift =
            static_cast<double>(d[a] > half_[a]) - static_cast<double>(d[a] < -half_[a]);
        d[a] -= shift * length_[a];
    }
    bool wrap_axis(Vec3& x, int a) const noexcept {
        if (x[a] >= lo_[a] && x[a] < hi_[a])
            return false;
        x[a] -= length_[a] * std::floor((x[a] - lo_[a]) / length_[a]);
        if (x[a] >= hi_[a]) // round-off of the floor above
            x[a] = lo_[a];
        return true;
    }

    Vec3 lo_, hi_, length_, half_;
};

/// No periodic axis.
using Open = Periodic<>;

} // namespace asperity::dem
