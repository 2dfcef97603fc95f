#pragma once
// Motions of the plates of the sheared parallel plates (ch. 3 §II.B):
//   Sliding          a prescribed translation whose velocity can change during a run (zero
//                    while the bed settles, then the shear velocity) without a jump in
//                    position (WallGroupTranslation's pose is t v: it cannot start late);
//   SlidingFreeAxis  Sliding across an axis plus WallGroupFreeAxis along it: the top plate,
//                    sheared at 12 cm/s along x and free along z under its weight, an applied
//                    force and the particles' load (dilatancy).
#include "asperity/core/error.hpp"
#include "asperity/dem/wall/wall_group_free_axis.hpp"

#include <cmath>
#include <span>
#include <vector>

namespace asperity::dem::scenario {

class Sliding {
public:
    explicit Sliding(const Vec3& velocity = Vec3::Zero()) { set_velocity(velocity); }

    /// Slides at `velocity` [m/s] from the current time on.
    void set_velocity(const Vec3& velocity) {
        for (int a = 0; a < 3; ++a)
            check::finite("sliding velocity", velocity[a]);
        offset_ = displacement();
        since_ = time_;
        velocity_ = velocity;
    }
    void advance(double t, double, const WallLoad&, double, const Vec3&) noexcept { time_ = t; }
    [[nodiscard]] RigidPose pose() const noexcept {
        return {displacement(), Quat::Identity(), velocity_, Vec3::Zero()};
    }
    [[nodiscard]] Vec3 pivot(const Vec3& centroid) const noexcept { return centroid; }

    [[nodiscard]] const Vec3& velocity() const noexcept { return velocity_; }
    /// Displacement since the start [m].
    [[nodiscard]] Vec3 displacement() const noexcept {
        return offset_ + (time_ - since_) * velocity_;
    }

    /// Checkpoint: time, time of the last velocity change, the displacement then, velocity.
    [[nodiscard]] std::vector<double> checkpoint_state() const {
        return {time_,       since_,        offset_.x(),   offset_.y(),
                offset_.z(), velocity_.x(), velocity_.y(), velocity_.z()};
    }
    void restore_checkpoint_state(std::span<const double> state) {
        asperity::dem::detail::check_state_size(state, 8);
        time_ = state[0];
        since_ = state[1];
        offset_ = Vec3(state[2], state[3], state[4]);
        velocity_ = Vec3(state[5], state[6], state[7]);
    }

private:
    Vec3 velocity_ = Vec3::Zero(), offset_ = Vec3::Zero();
    double time_ = 0.0, since_ = 0.0;
};

class SlidingFreeAxis {
public:
    /// axis, applied_force [N], mass [kg]: those of WallGroupFreeAxis (mass 0 = the members'
    /// total); velocity [m/s]: the sliding velocity, perpendicular to the axis.
    SlidingFreeAxis(const Vec3& axis, double applied_force, double mass = 0.0,
                    const Vec3& velocity = Vec3::Zero())
        : normal_(axis, applied_force, mass), axis_(axis.normalized()) {
        set_velocity(velocity);
    }

    /// Slides at `velocity` [m/s] (perpendicular to the free axis) from the current time on.
    void set_velocity(const Vec3& velocity) {
        const double along = velocity.dot(axis_);
        if (!(std::abs(along) <= 1e-12 * velocity.norm()))
            throw InvalidParameter("sliding velocity along the free axis", along,
                                   "0 m/s (slide across the free axis)");
        sliding_.set_velocity(velocity);
    }
    void advance(double t, double dt, const WallLoad& load, double members_mass,
                 const Vec3& gravity) noexcept {
        normal_.advance(t, dt, load, members_mass, gravity);
        sliding_.advance(t, dt, load, members_mass, gravity);
    }
    [[nodiscard]] RigidPose pose() const noexcept {
        RigidPose p = normal_.pose();
        p.displacement += sliding_.displacement();
        p.velocity += sliding_.velocity();
        return p;
    }
    [[nodiscard]] Vec3 pivot(const Vec3& centroid) const noexcept { return centroid; }

    /// The free-axis part: position() [m] and speed() [m/s] along the axis since the start.
    [[nodiscard]] const WallGroupFreeAxis& normal() const noexcept { return normal_; }
    /// The sliding part: velocity() [m/s], displacement() [m] since the start.
    [[nodiscard]] const Sliding& sliding() const noexcept { return sliding_; }

    /// Checkpoint: the free-axis state (2 numbers), then the sliding state.
    [[nodiscard]] std::vector<double> checkpoint_state() const {
        std::vector<double> out = normal_.checkpoint_state();
        const std::vector<double> slide = sliding_.checkpoint_state();
        out.insert(out.end(), slide.begin(), slide.end());
        return out;
    }
    void restore_checkpoint_state(std::span<const double> state) {
        asperity::dem::detail::check_state_size(state, 10);
        normal_.restore_checkpoint_state(state.first(2));
        sliding_.restore_checkpoint_state(state.subspan(2));
    }

private:
    WallGroupFreeAxis normal_;
    Vec3 axis_;
    Sliding sliding_;
};

} // namespace asperity::dem::scenario
