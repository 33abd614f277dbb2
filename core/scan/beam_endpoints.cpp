#include "core/scan/beam_endpoints.h"

#include <cmath>

namespace parkmap {

const std::vector<Eigen::Vector2d>& BeamEndpoints::of(const LaserScan& scan) {
  const size_t n = scan.ranges_m.size();
  if (cos_.size() != n || angle_min_rad_ != scan.angle_min_rad ||
      angle_increment_rad_ != scan.angle_increment_rad) {
    angle_min_rad_ = scan.angle_min_rad;
    angle_increment_rad_ = scan.angle_increment_rad;
    cos_.resize(n);
    sin_.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const double a = scan.angle(static_cast<int>(i));
      cos_[i] = std::cos(a);
      sin_[i] = std::sin(a);
    }
  }
  points_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double r = scan.ranges_m[i];
    points_[i] = {r * cos_[i], r * sin_[i]};
  }
  return points_;
}

}  // namespace parkmap
