#pragma once
// Observation models of the landmark kinds: how a landmark at m (world frame) is observed from
// a sensor pose s, z = h(s, m), in the sensor frame (x forward, y left). FastSLAM's per-landmark
// EKF (landmark_ekf.h) is written once against this interface; a kind is a struct with:
//   kDim, Vec, Mat; predict(s, m) = h(s, m); jacobian(s) = dh/dm; residual(z, zhat) = z - zhat
//   with any angle wrapped; invert(s, z) = m with h(s, m) = z; init_jacobian(s) = dm/dz; and
//   pose_jacobian(r, s, m) = dh/d(robot x, y, theta) for s = r * mount (FastSLAM 2.0 proposal).
#include <Eigen/Core>

#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"

namespace parkmap {

// A vehicle: its centre and long axis, theta taken modulo pi (DESIGN.md conventions). The
// observation is the detected vehicle pose relative to the sensor (paper section 2), so h is a
// rigid transform and its Jacobian a rotation: the EKF is exact apart from the wrap of theta.
struct VehicleLandmarkModel {
  static constexpr int kDim = 3;
  using Vec = Eigen::Vector3d;
  using Mat = Eigen::Matrix3d;

  static Vec predict(const Pose2& s, const Vec& m) {
    const Eigen::Vector2d p = s.inverse_transform({m.x(), m.y()});
    return {p.x(), p.y(), normalize_axis(m.z() - s.theta)};
  }
  static Mat jacobian(const Pose2& s) {
    Mat h = Mat::Identity();
    h.topLeftCorner<2, 2>() = s.rotation().transpose();
    return h;
  }
  static Vec residual(const Vec& z, const Vec& zhat) {
    return {z.x() - zhat.x(), z.y() - zhat.y(), axis_diff(z.z(), zhat.z())};
  }
  static Vec invert(const Pose2& s, const Vec& z) {
    const Eigen::Vector2d p = s.transform({z.x(), z.y()});
    return {p.x(), p.y(), normalize_axis(z.z() + s.theta)};
  }
  static Mat init_jacobian(const Pose2& s) { return jacobian(s).transpose(); }
  static Eigen::Matrix<double, 3, 3> pose_jacobian(const Pose2& r, const Pose2& s, const Vec& m) {
    Eigen::Matrix<double, 3, 3> g = Eigen::Matrix<double, 3, 3>::Zero();
    g.topRows<2>() = point_pose_jacobian(r, s, {m.x(), m.y()});
    g(2, 2) = -1.0;
    return g;
  }
  // d(R_s^T (p - t_s))/d(robot x, y, theta): -R_s^T for the position, -R_s^T J (p - t_r) for
  // the heading (J the 90 degree rotation; the mount offset turns with the robot).
  static Eigen::Matrix<double, 2, 3> point_pose_jacobian(const Pose2& r, const Pose2& s,
                                                         const Eigen::Vector2d& p) {
    const Eigen::Matrix2d rt = s.rotation().transpose();
    Eigen::Matrix<double, 2, 3> g;
    g.leftCols<2>() = -rt;
    g.col(2) = -rt * Eigen::Vector2d(-(p.y() - r.y), p.x() - r.x);
    return g;
  }
  static Vec normalize(Vec m) {
    m.z() = normalize_axis(m.z());
    return m;
  }
};

// A point (a tree trunk's centre, issue 10): its position in the sensor frame.
struct PointLandmarkModel {
  static constexpr int kDim = 2;
  using Vec = Eigen::Vector2d;
  using Mat = Eigen::Matrix2d;

  static Vec predict(const Pose2& s, const Vec& m) { return s.inverse_transform(m); }
  static Mat jacobian(const Pose2& s) { return s.rotation().transpose(); }
  static Vec residual(const Vec& z, const Vec& zhat) { return z - zhat; }
  static Vec invert(const Pose2& s, const Vec& z) { return s.transform(z); }
  static Mat init_jacobian(const Pose2& s) { return s.rotation(); }
  static Eigen::Matrix<double, 2, 3> pose_jacobian(const Pose2& r, const Pose2& s, const Vec& m) {
    return VehicleLandmarkModel::point_pose_jacobian(r, s, m);
  }
  static Vec normalize(const Vec& m) { return m; }
};

}  // namespace parkmap
