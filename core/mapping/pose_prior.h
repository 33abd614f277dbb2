#pragma once
// An absolute constraint on one refinement step's pose in the world frame (issue 20): where
// matching the step's scan against a saved map's structure placed it, with the match's
// covariance. In the pose graph (map_refinement.h) it is a robust factor to a fixed origin, and
// with priors present the first step is no longer held fixed: the saved map anchors the frame.
#include <Eigen/Core>

#include "core/geometry/pose2.h"

namespace parkmap {

struct PosePrior {
  int step = 0;                                              // index into the RefinementSteps
  Pose2 pose;                                                // robot pose, world frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of pose, world frame
  double score = 0.0;                                        // the match's score in [0, 1]
};

}  // namespace parkmap
