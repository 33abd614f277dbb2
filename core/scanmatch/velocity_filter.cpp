#include "core/scanmatch/velocity_filter.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>

namespace parkmap {

using Mat6 = Eigen::Matrix<double, 6, 6>;

VelocityFilter::VelocityFilter(const VelocityFilterNoise& noise) : noise_(noise) { reset(Pose2()); }

void VelocityFilter::reset(const Pose2& pose) {
  pose_ = pose;
  velocity_.setZero();
  P_.setZero();
  const double v = noise_.initial_speed_mps, w = noise_.initial_yaw_rate_radps;
  P_.bottomRightCorner<3, 3>() = Eigen::Vector3d(v * v, v * v, w * w).asDiagonal();
}

void VelocityFilter::move_to(const Pose2& pose) { pose_ = pose; }

const Pose2& VelocityFilter::predict(double dt_s) {
  const double dt = std::max(dt_s, 0.0);
  // Error state e = (pose error in the robot frame, velocity error): the pose error grows by
  // the velocity error times dt, and a heading error turns the travel into a lateral error.
  Mat6 F = Mat6::Identity();
  F.topRightCorner<3, 3>() = dt * Eigen::Matrix3d::Identity();
  F(0, 2) = -velocity_.y() * dt;
  F(1, 2) = velocity_.x() * dt;
  // White-noise acceleration integrated over dt (the discrete constant-velocity model).
  const double a2 = noise_.accel_mps2 * noise_.accel_mps2;
  const double w2 = noise_.yaw_accel_radps2 * noise_.yaw_accel_radps2;
  const Eigen::Vector3d q(a2, a2, w2);
  Mat6 Q = Mat6::Zero();
  Q.topLeftCorner<3, 3>() = (dt * dt * dt / 3.0) * q.asDiagonal();
  Q.topRightCorner<3, 3>() = (dt * dt / 2.0) * q.asDiagonal();
  Q.bottomLeftCorner<3, 3>() = (dt * dt / 2.0) * q.asDiagonal();
  Q.bottomRightCorner<3, 3>() = dt * q.asDiagonal();
  P_ = F * P_ * F.transpose() + Q;
  pose_ = pose_ * Pose2(velocity_.x() * dt, velocity_.y() * dt, velocity_.z() * dt);
  return pose_;
}

bool VelocityFilter::update(const Pose2& measured, const Eigen::Matrix3d& covariance_world) {
  const Pose2 d = pose_.between(measured);
  const Eigen::Vector3d z(d.x, d.y, d.theta);
  Eigen::Matrix3d Rt = Eigen::Matrix3d::Identity();
  Rt.topLeftCorner<2, 2>() = pose_.rotation().transpose();
  const Eigen::Matrix3d R = Rt * covariance_world * Rt.transpose();
  const Eigen::Matrix3d S = P_.topLeftCorner<3, 3>() + R + 1e-12 * Eigen::Matrix3d::Identity();
  const Eigen::LDLT<Eigen::Matrix3d> S_ldlt(S);
  if (noise_.gate_chi2 > 0.0 && z.dot(S_ldlt.solve(z)) > noise_.gate_chi2) return false;
  // K = P H^T S^-1 with H = [I 0]: the first three columns of P.
  const Eigen::Matrix<double, 6, 3> PHt = P_.leftCols<3>();
  const Eigen::Matrix<double, 6, 3> K = S_ldlt.solve(PHt.transpose()).transpose();
  const Eigen::Matrix<double, 6, 1> e = K * z;
  pose_ = pose_ * Pose2(e(0), e(1), e(2));
  velocity_ += e.tail<3>();
  Mat6 P = P_ - K * PHt.transpose();
  P_ = 0.5 * (P + P.transpose());
  return true;
}

}  // namespace parkmap
