#include "core/slam/motion_model.h"

#include <Eigen/Cholesky>
#include <cmath>

namespace parkmap {
namespace {

double gaussian(Rng& rng, double sigma) {
  if (sigma <= 0.0) return 0.0;
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

// The rotate-translate-rotate decomposition of an odometry step and the variances of its parts
// (see the header for the model).
struct OdometrySteps {
  double rot1 = 0.0, trans = 0.0, rot2 = 0.0;
  double var_rot1 = 0.0, var_trans = 0.0, var_rot2 = 0.0;
};

OdometrySteps decompose(const Pose2& delta, const SlamOptions& o) {
  OdometrySteps s;
  s.trans = std::hypot(delta.x, delta.y);
  // Below a millimetre the heading of the translation is noise: treat it as a pure turn.
  s.rot1 = s.trans > 1e-3 ? std::atan2(delta.y, delta.x) : 0.0;
  if (std::abs(s.rot1) > kPi / 2.0) {  // reversing
    s.rot1 = normalize_angle(s.rot1 + kPi);
    s.trans = -s.trans;
  }
  s.rot2 = normalize_angle(delta.theta - s.rot1);
  // Variances grow linearly with distance and turn (a random walk along the path), so the
  // spread accumulated over a metre or a radian does not depend on the scan rate.
  const double a_trans = std::abs(s.trans);
  const double rot_per_part = 0.5 * o.odom_noise_rot_per_m * o.odom_noise_rot_per_m * a_trans;
  const double rr2 = o.odom_noise_rot_per_rad * o.odom_noise_rot_per_rad;
  s.var_rot1 = rr2 * std::abs(s.rot1) + rot_per_part;
  s.var_trans = o.odom_noise_trans_per_m * o.odom_noise_trans_per_m * a_trans;
  s.var_rot2 = rr2 * std::abs(s.rot2) + rot_per_part;
  return s;
}

}  // namespace

Pose2 sample_odometry_motion(const Pose2& pose, const Pose2& delta, const SlamOptions& o,
                             Rng& rng) {
  const OdometrySteps s = decompose(delta, o);
  const double r1 = s.rot1 + gaussian(rng, std::sqrt(s.var_rot1));
  const double t = s.trans + gaussian(rng, std::sqrt(s.var_trans));
  const double r2 = s.rot2 + gaussian(rng, std::sqrt(s.var_rot2));
  const double heading = pose.theta + r1;
  return {pose.x + t * std::cos(heading), pose.y + t * std::sin(heading), heading + r2};
}

Pose2 sample_random_walk(const Pose2& pose, const SlamOptions& o, Rng& rng) {
  const double dx = gaussian(rng, o.random_walk_trans_m);
  const double dy = gaussian(rng, o.random_walk_trans_m);
  const double dth = gaussian(rng, o.random_walk_rot_rad);
  return pose * Pose2(dx, dy, dth);
}

MotionPrior odometry_motion_prior(const Pose2& pose, const Pose2& delta, const SlamOptions& o) {
  const OdometrySteps s = decompose(delta, o);
  const double h = pose.theta + s.rot1;
  const double c = std::cos(h), sn = std::sin(h);
  Eigen::Matrix3d a;           // d(x, y, theta) / d(rot1, trans, rot2)
  a << -s.trans * sn, c, 0.0,  //
      s.trans * c, sn, 0.0,    //
      1.0, 0.0, 1.0;
  MotionPrior prior;
  prior.mean = pose * delta;
  prior.cov = a * Eigen::Vector3d(s.var_rot1, s.var_trans, s.var_rot2).asDiagonal() * a.transpose();
  return prior;
}

MotionPrior random_walk_prior(const Pose2& pose, const SlamOptions& o) {
  MotionPrior prior;
  prior.mean = pose;
  const double vt = o.random_walk_trans_m * o.random_walk_trans_m;
  // Isotropic in x and y, so rotating the robot-frame spread into the world changes nothing.
  prior.cov = Eigen::Vector3d(vt, vt, o.random_walk_rot_rad * o.random_walk_rot_rad).asDiagonal();
  return prior;
}

Pose2 sample_pose(const Pose2& mean, const Eigen::Matrix3d& cov, Rng& rng) {
  if (cov.trace() < 1e-18) return mean;
  // A tiny jitter keeps the factorisation defined for rank-deficient covariances (e.g. a pure
  // straight step has no spread in one direction).
  const Eigen::LLT<Eigen::Matrix3d> llt(cov + 1e-14 * Eigen::Matrix3d::Identity());
  if (llt.info() != Eigen::Success) return mean;
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Vector3d n(n01(rng), n01(rng), n01(rng));
  const Eigen::Vector3d d = llt.matrixL() * n;
  return {mean.x + d.x(), mean.y + d.y(), mean.theta + d.z()};
}

}  // namespace parkmap
