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
  Pose2(double x_m, double y_m, double theta_rad) : x(x_m), y(y_m), theta(normalize_angle(theta_rad)) {}

  Eigen::Vector2d translation() const { return {x, y}; }
  Eigen::Matrix2d rotation() const {
    const double c = std::cos(theta), s = std::sin(theta);
    Eigen::Matrix2d r;
    r << c, -s, s, c;
    return r;
  }

  // this * other: `other` expressed in this pose's frame, returned in the parent frame.
  Pose2 operator*(const Pose2& other) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * other.x - s * other.y, y + s * other.x + c * other.y, theta + other.theta};
  }

  Pose2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, -theta};
  }

  // Maps a point from this pose's local frame to the parent frame.
  Eigen::Vector2d transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }

  // Maps a point from the parent frame into this pose's local frame.
  Eigen::Vector2d inverse_transform(const Eigen::Vector2d& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double dx = p.x() - x, dy = p.y() - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }

  // The pose of `to` expressed in this pose's frame: inverse() * to.
  Pose2 between(const Pose2& to) const { return inverse() * to; }
};

}  // namespace parkmap
