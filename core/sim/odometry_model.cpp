#include "core/sim/odometry_model.h"

#include <cmath>

namespace parkmap {

OdometryModel::OdometryModel(const SimOptions& options, SimRandom rng, const Pose2& start)
    : o_(options), rng_(std::move(rng)), pose_(start) {}

Pose2 OdometryModel::noisy_delta(const Pose2& delta) {
  const double d = std::hypot(delta.x, delta.y);
  const double turn = delta.theta;
  // Direction of travel in the robot frame (backwards motion keeps its sign through delta).
  const Eigen::Vector2d along =
      d > 1e-12 ? Eigen::Vector2d(delta.x / d, delta.y / d) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d across(-along.y(), along.x());
  const double dm = d * (1.0 + o_.odom_scale_error) +
                    rng_.normal(0.0, o_.odom_trans_sigma_per_sqrt_m * std::sqrt(d));
  const double lateral = rng_.normal(0.0, o_.odom_lateral_sigma_per_sqrt_m * std::sqrt(d));
  const double rot_sigma =
      std::sqrt(o_.odom_rot_sigma_per_sqrt_m * o_.odom_rot_sigma_per_sqrt_m * d +
                o_.odom_rot_sigma_per_sqrt_rad * o_.odom_rot_sigma_per_sqrt_rad * std::abs(turn));
  const double tm = turn * (1.0 + o_.odom_rot_scale_error) + o_.odom_yaw_bias_rad_per_m * d +
                    rng_.normal(0.0, rot_sigma);
  const Eigen::Vector2d t = dm * along + lateral * across;
  return {t.x(), t.y(), tm};
}

const Pose2& OdometryModel::step(const Pose2& true_prev, const Pose2& true_now) {
  pose_ = pose_ * noisy_delta(true_prev.between(true_now));
  return pose_;
}

}  // namespace parkmap
