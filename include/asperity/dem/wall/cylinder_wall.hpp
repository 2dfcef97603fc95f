#pragma once
// An infinite circular cylinder wall: axis through `point` along unit `axis`, radius R_c. With
// Side::inside the particles are inside (a drum or a pipe); with Side::outside they are
// outside (a rod). The wall may spin about its axis at a constant rate Omega (a rotating
// drum: the wall material moves at Omega axis x r) and translate at a constant velocity.
// Contact geometry is that of a flat wall at the nearest wall point (sphere_wall: R* = R_i,
// m* = m_i), which neglects the wall curvature: valid for R_c >> R_i (the error in R* is
// R_i / R_c, e.g. 1 % for a drum 100 radii wide). A particle centre exactly on the axis has
// no unique nearest point and gets no contact (it cannot touch an inside wall with
// R_c > R_i + range anyway).
#include "asperity/core/error.hpp"
#include "asperity/dem/wall/concepts.hpp"

#include <cstdint>

namespace asperity::dem {

class CylinderWall {
public:
    enum class Side { inside, outside };

    /// point [m] on the axis; axis: non-zero direction; radius [m] > 0; type: row of the
    /// type-pair table; angular_speed Omega [rad/s] about +axis (right-handed); velocity [m/s]
    /// of the axis (point(t) = point + velocity t).
    CylinderWall(const Vec3& point, const Vec3& axis, double radius, Side side, std::uint32_t type,
                 double angular_speed = 0.0, const Vec3& velocity = Vec3::Zero())
        : origin_(point), point_(point), velocity_(velocity),
          radius_(check::positive("cylinder radius", radius, "m")),
          angular_speed_(check::finite("angular_speed", angular_speed)), side_(side), type_(type) {
        check::positive("cylinder axis length", axis.norm());
        axis_ = axis.normalized();
    }

    [[nodiscard]] std::uint32_t type() const noexcept { return type_; }
    [[nodiscard]] const Vec3& axis() const noexcept { return axis_; }
    [[nodiscard]] const Vec3& point() const noexcept { return point_; }
    [[nodiscard]] double radius() const noexcept { return radius_; }
    [[nodiscard]] Side side() const noexcept { return side_; }
    [[nodiscard]] double angular_speed() const noexcept { return angular_speed_; }
    /// The load torque is reported about the axis point (its axial part drives a drum).
    [[nodiscard]] Vec3 torque_centre() const noexcept { return point_; }

    void move_to(double t) noexcept { point_ = origin_ + t * velocity_; }
    /// Spinning about its axis moves no surface point; the axis translates at |velocity| [m].
    [[nodiscard]] double approach_bound(double duration) const noexcept {
        return velocity_.norm() * duration;
    }

    template <class Sink>
    void for_each_contact(const Vec3& x, double reach, Sink&& sink) const {
        const Vec3 d = x - point_;
        const Vec3 radial = d - d.dot(axis_) * axis_;
        const double rho = radial.norm();
        if (rho == 0.0)
            return;
        const double distance = side_ == Side::inside ? radius_ - rho : rho - radius_;
        if (distance > 0.0 && distance < reach) {
            const Vec3 from_axis = radial * (radius_ / rho);
            const Vec3 spin = angular_speed_ * axis_;
            sink(WallContactPoint{x - radial + from_axis, velocity_ + spin.cross(from_axis), spin,
                                  0});
        }
    }

private:
    Vec3 origin_, point_, axis_, velocity_;
    double radius_;
    double angular_speed_;
    Side side_;
    std::uint32_t type_;
};

} // namespace asperity::dem
