#pragma once
// An infinite flat wall through `point` with unit `normal` pointing to the side where the
// particles are; it may translate at a constant velocity. A particle touches it when its
// centre is in front of the plane at a distance below R_i + range; the contact uses R* = R_i,
// m* = m_i (sphere_wall) and the wall's row of the type-pair table.
#include "asperity/core/error.hpp"
#include "asperity/dem/wall/concepts.hpp"

#include <cmath>
#include <cstdint>

namespace asperity::dem {

class PlaneWall {
public:
    /// point [m]; normal: non-zero (normalised here); type: row in the type-pair table;
    /// velocity [m/s]: the wall translates as point(t) = point + velocity t.
    PlaneWall(const Vec3& point, const Vec3& normal, std::uint32_t type,
              const Vec3& velocity = Vec3::Zero())
        : origin_(point), point_(point), velocity_(velocity), type_(type) {
        check::positive("plane wall normal length", normal.norm());
        normal_ = normal.normalized();
    }

    [[nodiscard]] std::uint32_t type() const noexcept { return type_; }
    [[nodiscard]] const Vec3& normal() const noexcept { return normal_; }
    [[nodiscard]] const Vec3& point() const noexcept { return point_; }
    [[nodiscard]] const Vec3& velocity() const noexcept { return velocity_; }
    [[nodiscard]] Vec3 torque_centre() const noexcept { return point_; }

    void move_to(double t) noexcept { point_ = origin_ + t * velocity_; }
    /// Only the velocity along the normal brings the plane closer to a point [m].
    [[nodiscard]] double approach_bound(double duration) const noexcept {
        return std::abs(velocity_.dot(normal_)) * duration;
    }

    template <class Sink>
    void for_each_contact(const Vec3& x, double reach, Sink&& sink) const {
        const double distance = (x - point_).dot(normal_);
        if (distance > 0.0 && distance < reach)
            sink(WallContactPoint{x - distance * normal_, velocity_, Vec3::Zero(), 0});
    }

private:
    Vec3 origin_, point_, normal_, velocity_;
    std::uint32_t type_;
};

} // namespace asperity::dem
