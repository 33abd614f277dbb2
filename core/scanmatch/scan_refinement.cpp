#include "core/scanmatch/scan_refinement.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace parkmap {

namespace {

struct Linearisation {
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // sum w J^T J
  Eigen::Vector3d g = Eigen::Vector3d::Zero();  // sum w J^T r
  double wrr = 0.0, wsum = 0.0, lever2 = 0.0, score = 0.0;
  int inliers = 0;
};

// One residual per point: the signed distance to the line of the cell's segment (a lone
// return: the distance to it). The line, not the segment: a point past a segment's end is most
// often on the surface's unseen continuation (the end of what the submap saw of a corridor wall),
// and an end-point residual there would pin the pose along the wall.
Linearisation linearise(const DistanceGrid& grid, const std::vector<Eigen::Vector2d>& points,
                        const Pose2& pose, const ScanMatchOptions& o) {
  Linearisation L;
  const PoseFrame frame(pose);
  const double inv2s2 = 1.0 / (2.0 * o.kernel_sigma_m * o.kernel_sigma_m);
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d q = frame.transform(p);
    const Eigen::Vector2i c = grid.cell_of(q);
    const int id = grid.nearest_segment(c.x(), c.y());
    if (id < 0) continue;
    const Segment& s = grid.segments()[static_cast<size_t>(id)];
    const Eigen::Vector2d ab = s.b - s.a;
    const double len2 = ab.squaredNorm();
    Eigen::Vector2d n;
    double r;
    if (len2 > 1e-12) {
      n = Eigen::Vector2d(-ab.y(), ab.x()) / std::sqrt(len2);
      r = n.dot(q - s.a);
    } else {
      const Eigen::Vector2d e = q - s.a;
      r = e.norm();
      if (r < 1e-9) continue;
      n = e / r;
    }
    if (std::abs(r) >= grid.max_distance_m()) continue;
    const Eigen::Vector2d arm = q - pose.translation();
    const Eigen::Vector3d J(n.x(), n.y(), n.x() * -arm.y() + n.y() * arm.x());
    const double w = std::abs(r) <= o.huber_m ? 1.0 : o.huber_m / std::abs(r);
    L.H += w * J * J.transpose();
    L.g += w * J * r;
    L.wrr += w * r * r;
    L.wsum += w;
    L.lever2 += arm.squaredNorm();
    L.score += std::exp(-r * r * inv2s2);
    ++L.inliers;
  }
  return L;
}

}  // namespace

Refinement refine_pose(const DistanceGrid& grid, const std::vector<Eigen::Vector2d>& points_robot,
                       const Pose2& start, const Pose2& prior, const ScanMatchOptions& o) {
  const double sl = std::max(o.linear_search_window_m, 1e-3);
  const double sa = std::max(o.angular_search_window_rad, 1e-3);
  const Eigen::Vector3d prior_info(1.0 / (sl * sl), 1.0 / (sl * sl), 1.0 / (sa * sa));
  const double s2min = o.min_sigma_m * o.min_sigma_m;

  Pose2 pose = start;
  Linearisation L = linearise(grid, points_robot, pose, o);
  for (int it = 0; it < o.refine_iterations && L.inliers >= 3; ++it) {
    const Eigen::Vector3d e(pose.x - prior.x, pose.y - prior.y,
                            angle_diff(pose.theta, prior.theta));
    // The prior enters in units of the floored residual variance, as the points do.
    Eigen::Matrix3d A = L.H;
    Eigen::Vector3d b = -L.g;
    for (int k = 0; k < 3; ++k) {
      A(k, k) += s2min * prior_info(k);
      b(k) -= s2min * prior_info(k) * e(k);
    }
    Eigen::Vector3d step = A.ldlt().solve(b);
    if (!step.allFinite()) break;
    // Solution remapping (Zhang, Kaess and Singh 2016, "On degeneracy of optimization-based
    // state estimation problems"): along directions the points hardly constrain (a corridor's
    // axis) the Gauss-Newton step follows noise in the submap's lines, so there the step goes to
    // the prior instead. Heading is scaled by the points' rms lever arm to compare directions.
    const double rho = std::sqrt(std::max(L.lever2 / L.inliers, 1e-6));
    const Eigen::DiagonalMatrix<double, 3> S(1.0, 1.0, rho), S_inv(1.0, 1.0, 1.0 / rho);
    const Eigen::Matrix3d Hn = S_inv * L.H * S_inv / L.inliers;  // per point, scaled
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(Hn);
    Eigen::Vector3d step_s = S * step;
    const Eigen::Vector3d pull_s = S * (-e);
    for (int k = 0; k < 3; ++k) {
      if (eig.eigenvalues()(k) >= o.min_constraint) continue;
      const Eigen::Vector3d v = eig.eigenvectors().col(k);
      step_s += v * (v.dot(pull_s) - v.dot(step_s));
    }
    step = S_inv * step_s;
    pose = Pose2(pose.x + step.x(), pose.y + step.y(), pose.theta + step.z());
    L = linearise(grid, points_robot, pose, o);
    if (step.head<2>().norm() < 1e-5 && std::abs(step.z()) < 1e-6) break;
  }

  Refinement out;
  out.pose = pose;
  out.inliers = L.inliers;
  out.score = points_robot.empty() ? 0.0 : L.score / static_cast<double>(points_robot.size());
  const double dof = std::max(L.wsum - 3.0, 1.0);
  out.rms_m = L.wsum > 0.0 ? std::sqrt(L.wrr / L.wsum) : 0.0;
  const double s2 = std::max(L.wrr / dof, s2min);
  Eigen::Matrix3d info = L.H / s2;
  for (int k = 0; k < 3; ++k) info(k, k) += prior_info(k);
  out.covariance = info.inverse();

  if (L.inliers >= 3) {
    const double n = static_cast<double>(L.inliers);
    const Eigen::Matrix3d& H = L.H;
    // Schur complements: the information left in translation once the heading is free, and
    // in heading once the translation is free. Tiny ridges keep the inverses defined.
    const Eigen::Matrix2d Htt = H.topLeftCorner<2, 2>() + 1e-9 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d Hta = H.topRightCorner<2, 1>();
    const double Haa = H(2, 2) + 1e-9;
    const Eigen::Matrix2d St = Htt - Hta * Hta.transpose() / Haa;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(St);
    out.min_translation_constraint = std::max(0.0, eig.eigenvalues()(0)) / n;
    out.weakest_direction = eig.eigenvectors().col(0).normalized();
    const double Sa = Haa - Hta.dot(Htt.ldlt().solve(Hta));
    out.rotation_constraint = std::max(0.0, Sa) / std::max(L.lever2, 1e-12);
  }
  return out;
}

}  // namespace parkmap
