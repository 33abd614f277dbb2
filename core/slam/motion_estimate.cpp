#include "core/slam/motion_estimate.h"

#include <Eigen/LU>
#include <cmath>

namespace parkmap {
namespace {

// d(x, y, theta) of a * b / d(a) and / d(b), both as (x, y, theta) vectors.
void compose_jacobians(const Pose2& a, const Pose2& b, Eigen::Matrix3d& ja, Eigen::Matrix3d& jb) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  ja << 1.0, 0.0, -s * b.x - c * b.y,  //
      0.0, 1.0, c * b.x - s * b.y,     //
      0.0, 0.0, 1.0;
  jb << c, -s, 0.0,  //
      s, c, 0.0,     //
      0.0, 0.0, 1.0;
}

}  // namespace

MotionEstimate compose_motion(const MotionEstimate& a, const MotionEstimate& b) {
  Eigen::Matrix3d ja, jb;
  compose_jacobians(a.delta, b.delta, ja, jb);
  MotionEstimate out;
  out.delta = a.delta * b.delta;
  out.cov = ja * a.cov * ja.transpose() + jb * b.cov * jb.transpose();
  return out;
}

MotionEstimate fuse_motions(const MotionEstimate& a, const MotionEstimate& b) {
  // x = a + K (b - a), K = Ca (Ca + Cb)^-1, C = (I - K) Ca: the same as the information form
  // (Ca^-1 + Cb^-1)^-1 where both are invertible, and defined where they are not. The tiny
  // jitter keeps S invertible when both sides are certain along the same direction.
  const Eigen::Matrix3d s = a.cov + b.cov + 1e-15 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d k = a.cov * s.inverse();
  const Eigen::Vector3d v(b.delta.x - a.delta.x, b.delta.y - a.delta.y,
                          angle_diff(b.delta.theta, a.delta.theta));
  const Eigen::Vector3d d = k * v;
  MotionEstimate out;
  out.delta = Pose2(a.delta.x + d.x(), a.delta.y + d.y(), a.delta.theta + d.z());
  const Eigen::Matrix3d c = (Eigen::Matrix3d::Identity() - k) * a.cov;
  out.cov = 0.5 * (c + c.transpose());
  return out;
}

Eigen::Matrix3d motion_covariance_in_world(const Pose2& pose, const Eigen::Matrix3d& cov) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r.topLeftCorner<2, 2>() = pose.rotation();
  return r * cov * r.transpose();
}

}  // namespace parkmap
