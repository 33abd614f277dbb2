#pragma once
// A relative motion with its gaussian uncertainty, and the two operations a motion model needs
// on them: chaining two steps and combining two independent measurements of one step (wheel
// odometry and scan matching, beyond the paper; slam.motion fused).
#include <Eigen/Core>

#include "core/geometry/pose2.h"

namespace parkmap {

struct MotionEstimate {
  Pose2 delta;  // motion in the frame of the pose it starts from
  // Covariance of (x, y, theta) of delta, m^2 and rad^2, in that same frame.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

// a then b (b in the frame a ends in): delta = a.delta * b.delta, covariance by first-order
// propagation of both (taken independent).
MotionEstimate compose_motion(const MotionEstimate& a, const MotionEstimate& b);

// The information-weighted combination of two independent estimates of the same motion (the
// product of the two gaussians, headings compared on the circle). Computed in Kalman form, so
// a zero or rank-deficient covariance on either side is allowed: a zero-covariance estimate wins
// along its certain directions.
MotionEstimate fuse_motions(const MotionEstimate& a, const MotionEstimate& b);

// `cov` (a motion's covariance in the frame of `pose`) in the world frame of pose * motion.
Eigen::Matrix3d motion_covariance_in_world(const Pose2& pose, const Eigen::Matrix3d& cov);

}  // namespace parkmap
