#include "core/mapping/gps_eval.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {

std::vector<GpsPair> match_gps(const Trajectory& trajectory, const std::vector<GpsFix>& fixes,
                               double max_gap_s, const Eigen::Vector2d& antenna_in_robot) {
  std::vector<GpsPair> out;
  if (trajectory.size() < 2) return out;
  auto position = [&](const Pose2& p) { return p.transform(antenna_in_robot); };
  size_t k = 0;  // trajectory[k].t_s <= fix time < trajectory[k + 1].t_s (fixes in time order)
  for (const GpsFix& f : fixes) {
    if (f.t_s < trajectory.front().t_s || f.t_s > trajectory.back().t_s) continue;
    if (k > 0 && trajectory[k].t_s > f.t_s) k = 0;  // fixes out of order: search again
    while (k + 2 < trajectory.size() && trajectory[k + 1].t_s <= f.t_s) ++k;
    const TimedPose& a = trajectory[k];
    const TimedPose& b = trajectory[k + 1];
    const double dt = b.t_s - a.t_s;
    if (dt > max_gap_s) continue;
    const double u = dt > 0.0 ? std::clamp((f.t_s - a.t_s) / dt, 0.0, 1.0) : 0.0;
    const Pose2 p(a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
                  a.pose.theta + u * angle_diff(b.pose.theta, a.pose.theta));
    out.push_back({f.t_s, position(p), {f.x_m, f.y_m}});
  }
  return out;
}

Pose2 fit_rigid_2d(const std::vector<Eigen::Vector2d>& from,
                   const std::vector<Eigen::Vector2d>& to) {
  const size_t n = std::min(from.size(), to.size());
  if (n == 0) return {};
  Eigen::Vector2d mf = Eigen::Vector2d::Zero(), mt = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < n; ++i) {
    mf += from[i];
    mt += to[i];
  }
  mf /= static_cast<double>(n);
  mt /= static_cast<double>(n);
  // Cross-covariance sum (to - mt)(from - mf)^T; R = U diag(1, det(U V^T)) V^T.
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (size_t i = 0; i < n; ++i) s += (to[i] - mt) * (from[i] - mf).transpose();
  double theta = 0.0;
  if (s.norm() > 1e-12) {
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(s, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix2d d = Eigen::Matrix2d::Identity();
    d(1, 1) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
    const Eigen::Matrix2d r = svd.matrixU() * d * svd.matrixV().transpose();
    theta = std::atan2(r(1, 0), r(0, 0));
  }
  const Pose2 rot(0.0, 0.0, theta);
  const Eigen::Vector2d t = mt - rot.transform(mf);
  return {t.x(), t.y(), theta};
}

GpsErrors gps_errors(const std::vector<GpsPair>& pairs) {
  GpsErrors e;
  e.pairs = static_cast<int>(pairs.size());
  if (pairs.empty()) return e;
  std::vector<Eigen::Vector2d> from, to;
  from.reserve(pairs.size());
  to.reserve(pairs.size());
  for (const GpsPair& p : pairs) {
    from.push_back(p.estimate);
    to.push_back(p.gps);
  }
  e.transform = fit_rigid_2d(from, to);
  double sum = 0.0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const double d = (e.transform.transform(from[i]) - to[i]).norm();
    e.error_m.push_back(d);
    sum += d * d;
    e.max_m = std::max(e.max_m, d);
  }
  e.rmse_m = std::sqrt(sum / static_cast<double>(pairs.size()));
  std::vector<double> sorted = e.error_m;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  e.median_m = sorted[sorted.size() / 2];
  return e;
}

}  // namespace parkmap
