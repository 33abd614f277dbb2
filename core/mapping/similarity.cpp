#include "core/mapping/similarity.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/box_intersection.h"

namespace parkmap {

double overlap_similarity(const OrientedBox& p, const OrientedBox& q) {
  const double total = p.area() + q.area();
  if (total <= 0.0) return 0.0;
  if (!may_overlap(p, std::hypot(p.length_m, p.width_m), q, std::hypot(q.length_m, q.width_m))) {
    return 0.0;
  }
  return std::clamp(2.0 * box_intersection_area(p, q) / total, 0.0, 1.0);
}

double angle_similarity(double theta_p_rad, double theta_q_rad) {
  return 1.0 - std::abs(std::sin(theta_p_rad - theta_q_rad));
}

double similarity(const OrientedBox& p, const OrientedBox& q) {
  const double g = angle_similarity(p.pose.theta, q.pose.theta);
  return g <= 0.0 ? 0.0 : std::min(overlap_similarity(p, q), g);
}

}  // namespace parkmap
