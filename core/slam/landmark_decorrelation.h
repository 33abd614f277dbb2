#pragma once
// Correlated observation errors of a vehicle landmark (issue 4, docs/slam.md 2026-12-17 s4).
// The detector's error for one vehicle depends on the view (which sides are seen, how far): on
// the simulator presets with exact odometry, the axis error of one vehicle drifts by ~2 deg as
// the robot passes it (+2 deg at 12 m, -0.5 deg at 7 m), with rms 0.86 deg of per-vehicle means
// against 1.0 deg within a vehicle. FastSLAM's EKF treats every update as independent (paper,
// section 2; Montemerlo et al.), so n updates from similar views shrink the landmark's
// covariance by 1/n and a later change of the bias is then blamed on the robot pose. Two
// counter-measures, both off by default (0):
//   - a floor under the landmark's covariance (the part of the error that views of one vehicle
//     share and averaging cannot remove): along / across its axis and in angle;
//   - updates of a landmark only after its view changed (bearing from the landmark to the sensor
//     or log range) by a minimum angle since the update last used; the observations between
//     still count as hits and keep it from being duplicated, but weigh no particle.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"
#include "core/slam/landmark.h"

namespace parkmap {

// Raises a vehicle landmark's std along / across its axis and in angle to at least the floors
// (0: no floor; point landmarks are left alone). Adds a diagonal in the landmark's frame: stays
// positive semi-definite.
inline void apply_covariance_floor(Landmark& lm, double floor_along_m, double floor_across_m,
                                   double floor_theta_rad) {
  if (lm.dim != 3) return;
  if (floor_along_m <= 0.0 && floor_across_m <= 0.0 && floor_theta_rad <= 0.0) return;
  const double th = lm.mean.z();
  const Eigen::Matrix2d r = Pose2(0.0, 0.0, th).rotation();
  const Eigen::Matrix2d local = r.transpose() * lm.cov.topLeftCorner<2, 2>() * r;
  Eigen::Matrix2d add = Eigen::Matrix2d::Zero();
  add(0, 0) = std::max(0.0, floor_along_m * floor_along_m - local(0, 0));
  add(1, 1) = std::max(0.0, floor_across_m * floor_across_m - local(1, 1));
  lm.cov.topLeftCorner<2, 2>() += r * add * r.transpose();
  lm.cov(2, 2) = std::max(lm.cov(2, 2), floor_theta_rad * floor_theta_rad);
}

// The view of `lm` from `sensor_xy`: bearing from the landmark to the sensor (world) and range.
struct LandmarkView {
  double bearing_rad = 0.0;
  double range_m = 0.0;
};

inline LandmarkView view_of(const Landmark& lm, const Eigen::Vector2d& sensor_xy) {
  const Eigen::Vector2d d = sensor_xy - lm.mean.head<2>();
  return {std::atan2(d.y(), d.x()), d.norm()};
}

// How much the view changed (rad): the bearing change and the log range ratio combined.
inline double view_change_rad(const LandmarkView& a, const LandmarkView& b) {
  const double db = angle_diff(a.bearing_rad, b.bearing_rad);
  const double dr = std::log(std::max(a.range_m, 0.1) / std::max(b.range_m, 0.1));
  return std::hypot(db, dr);
}

}  // namespace parkmap
