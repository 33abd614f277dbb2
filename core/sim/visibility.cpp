#include "core/sim/visibility.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkmap {

std::vector<SideCoverage> side_coverage(const LaserScan& scan, const Pose2& robot_pose,
                                        const std::vector<OrientedBox>& vehicles,
                                        double tolerance_m) {
  std::vector<SideCoverage> out(vehicles.size());
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> lo(vehicles.size() * 4, inf), hi(vehicles.size() * 4, -inf);
  const Pose2 sensor = robot_pose * scan.sensor_in_robot;
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.is_valid(i)) continue;
    const Eigen::Vector2d p = sensor.transform(scan.point(i));
    for (size_t v = 0; v < vehicles.size(); ++v) {
      const OrientedBox& b = vehicles[v];
      const double hl = 0.5 * b.length_m, hw = 0.5 * b.width_m;
      const double reach = std::hypot(hl, hw) + tolerance_m;
      if ((p - b.pose.translation()).squaredNorm() > reach * reach) continue;
      const Eigen::Vector2d l = b.pose.inverse_transform(p);
      // Side k: its line, and the coordinate along it (sides +x, +y, -x, -y).
      const double dist[4] = {std::abs(l.x() - hl), std::abs(l.y() - hw), std::abs(l.x() + hl),
                              std::abs(l.y() + hw)};
      const double along[4] = {l.y(), l.x(), l.y(), l.x()};
      const double half[4] = {hw, hl, hw, hl};
      bool counted = false;
      for (int k = 0; k < 4; ++k) {
        if (dist[k] > tolerance_m || std::abs(along[k]) > half[k] + tolerance_m) continue;
        const double a = std::clamp(along[k], -half[k], half[k]);
        lo[v * 4 + k] = std::min(lo[v * 4 + k], a);
        hi[v * 4 + k] = std::max(hi[v * 4 + k], a);
        counted = true;
      }
      out[v].points += counted ? 1 : 0;
    }
  }
  for (size_t v = 0; v < vehicles.size(); ++v) {
    for (int k = 0; k < 4; ++k) {
      out[v].extent_m[k] = hi[v * 4 + k] >= lo[v * 4 + k] ? hi[v * 4 + k] - lo[v * 4 + k] : 0.0;
    }
  }
  return out;
}

std::vector<bool> seen_vehicles(const LaserScan& scan, const Pose2& robot_pose,
                                const std::vector<OrientedBox>& vehicles, double min_side_m,
                                double tolerance_m) {
  const auto cov = side_coverage(scan, robot_pose, vehicles, tolerance_m);
  std::vector<bool> seen(cov.size());
  for (size_t v = 0; v < cov.size(); ++v) seen[v] = cov[v].two_sides(min_side_m);
  return seen;
}

}  // namespace parkmap
