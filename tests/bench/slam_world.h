#pragma once
// The synthetic car park of the SLAM and map benchmarks (slam_bench.cpp, map_bench.cpp): two
// facing rows of perpendicular cars, one every 2.5 m on both sides of a straight aisle
// (y = +-6 m), centred on x = 0, seen by an exact sensor (sensor frame = robot frame).
#include <cmath>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"
#include "core/landmark/observation.h"
#include "core/scan/laser_scan.h"
#include "core/slam/slam_options.h"

namespace parkmap::bench {

inline constexpr double kPitchM = 2.5;
inline constexpr double kAisleHalfWidthM = 6.0;
inline constexpr double kStepM = 0.25;
inline constexpr int kStepsPerDrive = 40;

inline std::vector<Pose2> car_row(int n) {
  std::vector<Pose2> cars;
  const int per_row = (n + 1) / 2;
  const double x0 = -0.5 * kPitchM * (per_row - 1);
  for (int i = 0; i < n; ++i) {
    const double x = x0 + kPitchM * (i / 2);
    cars.push_back({x, (i % 2 == 0) ? kAisleHalfWidthM : -kAisleHalfWidthM, kPi / 2.0});
  }
  return cars;
}

// An empty 361-beam scan (nothing returned) at time t_s: no beam hides a landmark. 30 m maximum
// range by default, as the simulated LMS (core/sim/sim_options.h).
inline LaserScan empty_scan(double t_s, double max_range_m = 30.0) {
  LaserScan s;
  s.t_s = t_s;
  s.angle_min_rad = -kPi / 2.0;
  s.angle_increment_rad = kPi / 360.0;
  s.max_range_m = max_range_m;
  s.ranges_m.assign(361, static_cast<float>(max_range_m));
  s.mark_valid_by_range();
  return s;
}

// Exact observations of the cars seen from `robot` (sensor = robot frame): in front of it and
// within `range_m`; with `everywhere`, of every car (to build a state holding all of them).
inline std::vector<LandmarkObservation> observe(const std::vector<Pose2>& cars, const Pose2& robot,
                                                double range_m, const SlamOptions& o,
                                                bool everywhere = false) {
  std::vector<LandmarkObservation> obs;
  for (const Pose2& c : cars) {
    const Pose2 z = robot.between(c);
    if (!everywhere && (z.x < 0.5 || z.translation().norm() > range_m)) continue;
    LandmarkObservation ob;
    ob.z = {z.x, z.y, normalize_axis(z.theta)};
    ob.noise.setZero();
    const double sxy = o.obs_sigma_xy_m + o.obs_sigma_xy_per_m * z.translation().norm();
    ob.noise(0, 0) = ob.noise(1, 1) = sxy * sxy;
    ob.noise(2, 2) = o.obs_sigma_theta_rad * o.obs_sigma_theta_rad;
    ob.support = 0.8;
    obs.push_back(ob);
  }
  return obs;
}

}  // namespace parkmap::bench
