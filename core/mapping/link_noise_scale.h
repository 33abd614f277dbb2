#pragma once
// The scan links' noise measured in the run itself (mapping.refine_link_noise_from_data; issue
// 17). On the simulated logs a scan link's covariance is honest (mean chi2 0.84 against the
// truth); on the real CARMEN logs, subsampled to scans up to 1 m and 30 deg apart, their errors
// are 2-4x what it says in std (median chi2 9-17 against the logs' corrected poses), so the
// pose graph trusts them more than the wheel odometry beside them. Each step with both measures
// the same motion twice; their difference has the covariance of the two together, so the
// difference's chi2 over the run tells how much wider the links' covariance must be, taking the
// odometry's model as given.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"

namespace parkmap {

// One step measured by both: `difference` = calibrated odometry minus scan link, (x, y, theta)
// in the previous step's robot frame (theta wrapped), m and rad; the two covariances in that
// frame (m^2, rad^2).
struct MotionPair {
  Eigen::Vector3d difference = Eigen::Vector3d::Zero();
  Eigen::Matrix3d odometry_cov = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d link_cov = Eigen::Matrix3d::Identity();
};

// The odometry's measured motion corrected by a calibration c (pose_graph.h: distance / (1 +
// c0), turn without the drift c2 x distance, / (1 + c1)), as the pose graph's odometry factor
// compares it.
Eigen::Vector3d calibrated_motion(const Pose2& measured, const Eigen::Vector3d& c);

// The factor k >= 1 on every link's covariance for which the `quantile` (in (0, 1)) over `pairs`
// of difference' (odometry_cov + k link_cov)^-1 difference is that quantile of a chi2 with 3
// degrees of freedom (the median: 2.366; 0.9: 6.25): 1 when it is already at or below it (links
// at least as good as they say, the simulated logs), at most `max_scale`. Fewer than `min_pairs`
// pairs: 1. A quantile above the median weighs the links' heavy tail (on the real logs their mean
// chi2 is 2-7x the median). Pure function.
double link_noise_scale(const std::vector<MotionPair>& pairs, double max_scale,
                        double quantile = 0.5, size_t min_pairs = 20);

}  // namespace parkmap
