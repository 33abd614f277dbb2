#pragma once
// Absolute trajectory error against a reference path (issue 17; Sturm et al. 2012's ATE): each
// reference pose is paired with the estimated pose nearest to it in time, the best rigid
// transform (rotation + translation, no scale: the frames differ by where each path starts) maps
// the estimate onto the reference by least squares over the pairs, and the residual distances
// give the RMSE (the ATE) and the maximum.
#include <vector>

#include "core/geometry/pose2.h"
#include "core/geometry/timed_pose.h"

namespace parkmap {

struct TrajectoryPair {
  double t_s = 0.0;  // the reference pose's time
  Pose2 estimate;    // the estimate's frame
  Pose2 reference;   // the reference's frame
};

// For every reference pose, the estimated pose nearest in time if within max_dt_s of it.
// Both in time order.
std::vector<TrajectoryPair> match_by_time(const Trajectory& estimate, const Trajectory& reference,
                                          double max_dt_s);

struct TrajectoryAte {
  int pairs = 0;
  double ate_m = 0.0;  // RMSE of the position residuals after the fit
  double max_m = 0.0;
  double mean_m = 0.0;
  double heading_rmse_rad = 0.0;  // of the heading residuals after the fit's rotation
  Pose2 transform;                // estimate frame -> reference frame
};

// The fit and residuals over `pairs`; zeros when there are none.
TrajectoryAte trajectory_ate(const std::vector<TrajectoryPair>& pairs);

}  // namespace parkmap
