#pragma once
// A rectangle with a pose: centre (x, y) and the direction theta of its long (length) axis.
#include <array>

#include "core/geometry/polygon.h"
#include "core/geometry/pose2.h"

namespace parkmap {

struct OrientedBox {
  Pose2 pose;             // centre and long-axis direction, in the frame of use
  double length_m = 0.0;  // extent along the axis
  double width_m = 0.0;   // extent across the axis

  // Corners counter-clockwise, starting at (+L/2, -W/2) in the box frame.
  std::array<Eigen::Vector2d, 4> corners() const {
    const double hl = 0.5 * length_m, hw = 0.5 * width_m;
    return {pose.transform({hl, -hw}), pose.transform({hl, hw}), pose.transform({-hl, hw}),
            pose.transform({-hl, -hw})};
  }
  Polygon polygon() const {
    const auto c = corners();
    return Polygon(c.begin(), c.end());
  }
  // Whether p (same frame as pose) lies inside or on the boundary.
  bool contains(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d l = pose.inverse_transform(p);
    return std::abs(l.x()) <= 0.5 * length_m && std::abs(l.y()) <= 0.5 * width_m;
  }
  double area() const { return length_m * width_m; }
  // Same pose, sides scaled by `ratio` (inner/outer gating boxes, section 3.2).
  OrientedBox scaled(double ratio) const { return {pose, length_m * ratio, width_m * ratio}; }
};

}  // namespace parkmap
