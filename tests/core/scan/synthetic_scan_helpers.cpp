#include "tests/core/scan/synthetic_scan_helpers.h"

#include <cmath>
#include <limits>
#include <random>

namespace parkmap::test {

void SyntheticWorld::add_box(const OrientedBox& box) {
  const auto c = box.corners();
  for (int i = 0; i < 4; ++i)
    add_wall(c[static_cast<size_t>(i)], c[static_cast<size_t>((i + 1) % 4)]);
}

void SyntheticWorld::add_wall(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Segment s;
  s.a = a;
  s.b = b;
  walls.push_back(s);
}

LaserScan ray_cast(const SyntheticWorld& world, int beams, double angle_min_rad, double fov_rad,
                   double max_range_m, double noise_m, unsigned seed) {
  LaserScan scan;
  scan.angle_min_rad = angle_min_rad;
  scan.angle_increment_rad = beams > 1 ? fov_rad / (beams - 1) : 0.0;
  scan.max_range_m = max_range_m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < beams; ++i) {
    const double a = scan.angle(i);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = std::numeric_limits<double>::infinity();
    for (const auto& w : world.walls) {
      // Solve t d = w.a + s (w.b - w.a), t > 0, s in [0, 1].
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * (-e.y()) - d.y() * (-e.x());
      if (std::abs(den) < 1e-12) continue;
      const double t = (w.a.x() * (-e.y()) - w.a.y() * (-e.x())) / den;
      const double s = (d.x() * w.a.y() - d.y() * w.a.x()) / den;
      if (t > 1e-9 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
    }
    const double noise = noise_m > 0.0 ? noise_m * u(rng) : 0.0;
    scan.ranges_m.push_back(std::isfinite(best) ? static_cast<float>(best + noise)
                                                : static_cast<float>(max_range_m));
  }
  scan.mark_valid_by_range();
  return scan;
}

Segment seen_part(const LaserScan& scan, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Segment s;
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.is_valid(i) || point_segment_distance(scan.point(i), a, b) > 0.05) continue;
    if (s.first_beam < 0) {
      s.first_beam = i;
      s.a = scan.point(i);
    }
    s.last_beam = i;
    s.b = scan.point(i);
  }
  return s;
}

}  // namespace parkmap::test
