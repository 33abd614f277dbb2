#include "core/geometry/bearing_span.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {

BearingSpan bearing_span(const OrientedBox& box) {
  BearingSpan b;
  b.centre_rad = std::atan2(box.pose.y, box.pose.x);
  // Only the two extreme corners need a bearing: within a span below pi, corner j lies
  // clockwise of corner i exactly when cross(i, j) < 0, a total order, so one pass finds the
  // most clockwise and the most anticlockwise corner (atan2 was 4 of every 5 calls of the
  // negative evidence in the profile of session 6, tests/bench/profile.md).
  const auto corners = box.corners();
  const auto cross = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return p.x() * q.y() - p.y() * q.x();
  };
  size_t lo = 0, hi = 0;
  for (size_t j = 1; j < corners.size(); ++j) {
    if (cross(corners[lo], corners[j]) < 0.0) lo = j;
    if (cross(corners[hi], corners[j]) > 0.0) hi = j;
  }
  const auto offset = [&](const Eigen::Vector2d& corner) {
    return angle_diff(std::atan2(corner.y(), corner.x()), b.centre_rad);
  };
  b.lo_rad = std::min(0.0, offset(corners[lo]));
  b.hi_rad = std::max(0.0, offset(corners[hi]));
  return b;
}

}  // namespace parkmap
