#pragma once
// Test and benchmark helper: small polygon worlds in the world frame (a room with pillars, a long
// featureless corridor, a car park with parked cars, a single wall) and exact ray-cast scans of
// them from a known robot pose, with optional deterministic range noise. Header-only so the
// benchmark (tests/bench) can use it too.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/scan/laser_scan.h"

namespace parkmap::test {

struct World {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walls;  // world frame, metres

  void wall(double ax, double ay, double bx, double by) { walls.push_back({{ax, ay}, {bx, by}}); }
  // A box centred at (cx, cy) with half sizes (hx, hy), turned by theta.
  void box(double cx, double cy, double hx, double hy, double theta = 0.0) {
    const Pose2 c(cx, cy, theta);
    const Eigen::Vector2d k[4] = {c.transform({-hx, -hy}), c.transform({hx, -hy}),
                                  c.transform({hx, hy}), c.transform({-hx, hy})};
    for (int i = 0; i < 4; ++i) walls.push_back({k[i], k[(i + 1) % 4]});
  }
};

// A 12 x 8 m room with two pillars and a cupboard: constrains every direction.
inline World room() {
  World w;
  w.box(0.0, 0.0, 6.0, 4.0);
  w.box(2.0, 1.5, 0.2, 0.2);
  w.box(-2.5, -2.0, 0.3, 0.3, 0.4);
  w.box(-5.5, 2.5, 0.5, 1.0);
  return w;
}

// Two parallel walls 2.4 m apart along x, far longer than any range: nothing fixes x.
inline World corridor() {
  World w;
  w.wall(-500.0, -1.2, 500.0, -1.2);
  w.wall(-500.0, 1.2, 500.0, 1.2);
  return w;
}

// A 60 x 30 m car park: outer walls, two rows of cars (4.5 x 1.8 m) with some bays empty, pillars.
inline World car_park() {
  World w;
  w.box(0.0, 0.0, 30.0, 15.0);
  for (int i = 0; i < 20; ++i) {
    if (i % 7 == 3) continue;
    const double x = -24.0 + 2.6 * i;
    w.box(x, 8.0, 0.9, 2.25, 0.02 * (i % 3));
    if (i % 5 != 1) w.box(x + 0.3, -8.0, 0.9, 2.25, -0.03 * (i % 2));
  }
  for (int i = 0; i < 6; ++i) w.box(-25.0 + 10.0 * i, (i % 2) * 8.0 - 4.0, 0.3, 0.3);
  return w;
}

inline World single_wall() {
  World w;
  w.wall(-20.0, 3.0, 20.0, 3.0);
  return w;
}

// A scan from robot pose `pose` (sensor at the robot origin) of `beams` beams over `fov_rad`
// centred ahead; ranges >= max_range_m are no-return. noise_m > 0 adds uniform range error.
inline LaserScan cast(const World& world, const Pose2& pose, int beams = 361,
                      double fov_rad = 3.14159265358979, double max_range_m = 30.0,
                      double noise_m = 0.0, unsigned seed = 1) {
  LaserScan scan;
  scan.angle_min_rad = -fov_rad / 2.0;
  scan.angle_increment_rad = beams > 1 ? fov_rad / (beams - 1) : 0.0;
  scan.max_range_m = max_range_m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < beams; ++i) {
    const double a = pose.theta + scan.angle(i);
    const Eigen::Vector2d d(std::cos(a), std::sin(a)), o = pose.translation();
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [p, q] : world.walls) {
      const Eigen::Vector2d e = q - p, f = p - o;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (f.x() * e.y() - f.y() * e.x()) / den;
      const double s = (f.x() * d.y() - f.y() * d.x()) / den;
      if (t > 1e-9 && s >= 0.0 && s <= 1.0) best = std::min(best, t);
    }
    const double noise = noise_m > 0.0 ? noise_m * u(rng) : 0.0;
    scan.ranges_m.push_back(best < max_range_m ? static_cast<float>(best + noise)
                                               : static_cast<float>(max_range_m));
  }
  scan.mark_valid_by_range();
  return scan;
}

}  // namespace parkmap::test
