#pragma once
// Motion models of FastSLAM's proposal: each particle draws its own pose after a scan step.
#include <Eigen/Core>
#include <random>

#include "core/geometry/pose2.h"
#include "core/slam/slam_options.h"

namespace parkmap {

using Rng = std::mt19937_64;

// Odometry motion model (rotate, translate, rotate): `delta` is the odometry's motion since the
// previous scan in the previous robot frame. Each part is perturbed with a zero-mean gaussian
// whose variance grows linearly with the motion (a random walk along the path, the way
// odometry errors accumulate, and independent of the scan rate):
//   var(trans) = odom_noise_trans_per_m^2 |trans|,
//   var(rot_i) = odom_noise_rot_per_rad^2 |rot_i| + odom_noise_rot_per_m^2 |trans| / 2,
// so the options are the stds accumulated over one metre or one radian. Driving backwards is
// a negative translation, not a half turn. Returns the sampled pose.
Pose2 sample_odometry_motion(const Pose2& pose, const Pose2& delta, const SlamOptions& options,
                             Rng& rng);

// Laser-only mode (no odometry): a zero-mean random walk in the robot frame with per-scan
// stds random_walk_trans_m (x and y) and random_walk_rot_rad.
Pose2 sample_random_walk(const Pose2& pose, const SlamOptions& options, Rng& rng);

// A gaussian over the robot pose after a scan step (world frame, (x, y, theta)): the prior of
// FastSLAM 2.0's proposal, which the observations then sharpen before the particle samples.
struct MotionPrior {
  Pose2 mean;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
};

// The odometry model above linearised: mean = pose * delta, covariance = A diag(var(rot1),
// var(trans), var(rot2)) A^T with A the Jacobian of the pose in the three parts.
MotionPrior odometry_motion_prior(const Pose2& pose, const Pose2& delta,
                                  const SlamOptions& options);

// The random walk above as a gaussian (its robot-frame spread rotated into the world).
MotionPrior random_walk_prior(const Pose2& pose, const SlamOptions& options);

// A draw from N(mean, cov) (theta wrapped); the mean itself when cov is (numerically) zero.
Pose2 sample_pose(const Pose2& mean, const Eigen::Matrix3d& cov, Rng& rng);

}  // namespace parkmap
