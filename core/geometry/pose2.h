#pragma once
// SE(2) pose: position (x, y) in metres and heading theta in radians, theta kept in (-pi, pi].
#include <Eigen/Core>

#include "core/geometry/angle.h"

namespace parkmap {

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Pose2() = default;
  Pose2(double x_m, double y_m, double theta_rad)
      : x(x_m), y(y_m), theta(normalize_angle(theta_rad)) {}

  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Matrix2d rotation() const {
    const double c = std::cos(theta), s = std::sin(theta);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
  }

  // this * other: `other` expressed in this pose's frame, returned in the parent frame.
  Pose2 operator*(const Pose2& other) const;

  Pose2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, -theta};
  }

  // Maps a point from this pose's local frame to the parent frame.
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const;

  // Maps a point from the parent frame into this pose's local frame.
  Eigen::Vector2d inverse_transform(const Eigen::Vector2d& p) const;

  // The pose of `to` expressed in this pose's frame: inverse() * to.
  Pose2 between(const Pose2& to) const { return inverse() * to; }
};

// A pose with its cos / sin computed once, for code that applies one pose to many points or
// poses (a hypothesis' box frame to every segment, a particle's sensor to every landmark). Pose2's
// own methods are these, so both give the same bits.
struct PoseFrame {
  explicit PoseFrame(const Pose2& p) : pose(p), c(std::cos(p.theta)), s(std::sin(p.theta)) {}

  Pose2 operator*(const Pose2& other) const {
    return {pose.x + c * other.x - s * other.y, pose.y + s * other.x + c * other.y,
            pose.theta + other.theta};
  }
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const {
    return {pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()};
  }
  Eigen::Vector2d inverse_transform(const Eigen::Vector2d& p) const {
    const double dx = p.x() - pose.x, dy = p.y() - pose.y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }

  Pose2 pose;
  double c, s;
};

inline Pose2 Pose2::operator*(const Pose2& other) const { return PoseFrame(*this) * other; }
inline Eigen::Vector2d Pose2::transform(const Eigen::Vector2d& p) const {
  return PoseFrame(*this).transform(p);
}
inline Eigen::Vector2d Pose2::inverse_transform(const Eigen::Vector2d& p) const {
  return PoseFrame(*this).inverse_transform(p);
}

}  // namespace parkmap
