#pragma once
// A trajectory against GPS fixes (issue 10; Victoria Park): each fix is matched in time to the
// trajectory (linear interpolation between the two poses around it), the best rigid transform
// (rotation + translation, no scale) from the trajectory's world frame onto the GPS frame is
// found by least squares over the pairs (2D Kabsch/Umeyama), and the residual distances give
// the RMSE and the maximum error. The world frames differ by an unknown rigid motion (the
// origin is the first scan's pose), hence the fit.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/gps_fix.h"
#include "core/geometry/pose2.h"
#include "core/geometry/timed_pose.h"

namespace parkmap {

struct GpsPair {
  double t_s = 0.0;
  Eigen::Vector2d estimate = Eigen::Vector2d::Zero();  // trajectory, its world frame
  Eigen::Vector2d gps = Eigen::Vector2d::Zero();       // GPS frame (east, north)
};

// Fixes inside the trajectory's time span whose two neighbouring poses are at most max_gap_s
// apart (a longer gap has no estimate to interpolate). `antenna_in_robot`: where the position
// is read on the robot (robot frame), e.g. the GPS antenna. Trajectory in time order.
std::vector<GpsPair> match_gps(const Trajectory& trajectory, const std::vector<GpsFix>& fixes,
                               double max_gap_s = 1.0,
                               const Eigen::Vector2d& antenna_in_robot = Eigen::Vector2d::Zero());

// Least-squares rigid transform T minimising sum |T(from_i) - to_i|^2 (Umeyama 1991 without
// scale: the SVD of the cross-covariance, reflection excluded). Needs >= 2 pairs; with fewer,
// or all points equal, returns the translation between the means and no rotation.
Pose2 fit_rigid_2d(const std::vector<Eigen::Vector2d>& from,
                   const std::vector<Eigen::Vector2d>& to);

struct GpsErrors {
  int pairs = 0;
  double rmse_m = 0.0;
  double max_m = 0.0;
  double median_m = 0.0;
  Pose2 transform;              // trajectory world frame -> GPS frame
  std::vector<double> error_m;  // per pair, after the fit
};

// Fit and residuals over `pairs` (all of them: GPS jumps count as errors too).
GpsErrors gps_errors(const std::vector<GpsPair>& pairs);

}  // namespace parkmap
