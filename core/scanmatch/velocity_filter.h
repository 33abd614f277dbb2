#pragma once
// A constant-velocity Kalman filter on the laser odometry's pose (beyond the paper, issue 17):
// the state is the robot pose (world frame) and its body-frame velocity; the scan matches are
// measurements of the pose with their covariances. Laser only it gives the next scan's guess,
// carries the path through rejected matches at the last velocity (instead of holding still),
// takes a degenerate match's free direction from the motion prior (the match's covariance is
// the search window's there) and damps a single bad match, whose correction a car cannot make
// in one scan period. Not thread-safe.
#include <Eigen/Core>

#include "core/geometry/pose2.h"

namespace parkmap {

struct VelocityFilterNoise {
  double accel_mps2 = 2.0;              // std of the linear acceleration (white noise), m/s^2
  double yaw_accel_radps2 = 1.0;        // std of the yaw acceleration, rad/s^2
  double initial_speed_mps = 5.0;       // std of the unknown velocity at the start, m/s
  double initial_yaw_rate_radps = 1.0;  // ... of the yaw rate, rad/s
  double gate_chi2 = 0.0;  // a match farther than this (Mahalanobis^2) is refused; 0 off
};

class VelocityFilter {
 public:
  explicit VelocityFilter(const VelocityFilterNoise& noise = {});

  // Starts again at `pose` (world frame), exact, with an unknown velocity (zero mean).
  void reset(const Pose2& pose);
  // Moves `pose` and its covariance but keeps the velocity and its uncertainty: the pose was
  // moved by something else (wheel odometry) since the last match.
  void move_to(const Pose2& pose);
  // Moves the pose by the velocity over dt_s seconds (negative: 0) and grows the covariance by
  // the acceleration noise. Returns the predicted pose.
  const Pose2& predict(double dt_s);
  // Corrects the pose and the velocity by a measured pose (world frame) with its covariance
  // (world frame, x y theta). Returns false, changing nothing, when the gate refuses it.
  bool update(const Pose2& measured, const Eigen::Matrix3d& covariance_world);

  const Pose2& pose() const { return pose_; }
  // Forward, lateral (m/s) and yaw rate (rad/s), in the robot frame.
  const Eigen::Vector3d& velocity() const { return velocity_; }
  // Covariance of the pose, robot frame (x y theta): m^2, rad^2.
  Eigen::Matrix3d pose_covariance() const { return P_.topLeftCorner<3, 3>(); }
  // Covariance of the velocity (forward, lateral, yaw rate), m^2/s^2 and rad^2/s^2.
  Eigen::Matrix3d velocity_covariance() const { return P_.bottomRightCorner<3, 3>(); }

 private:
  VelocityFilterNoise noise_;
  Pose2 pose_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  // Of the error state (pose error in the robot frame, velocity error).
  Eigen::Matrix<double, 6, 6> P_ = Eigen::Matrix<double, 6, 6>::Zero();
};

}  // namespace parkmap
