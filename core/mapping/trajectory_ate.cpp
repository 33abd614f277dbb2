#include "core/mapping/trajectory_ate.h"

#include <algorithm>
#include <cmath>

#include "core/mapping/gps_eval.h"

namespace parkmap {

std::vector<TrajectoryPair> match_by_time(const Trajectory& estimate, const Trajectory& reference,
                                          double max_dt_s) {
  std::vector<TrajectoryPair> pairs;
  if (estimate.empty()) return pairs;
  size_t j = 0;
  for (const TimedPose& r : reference) {
    // Advance to the last estimate not after r (both are in time order).
    while (j + 1 < estimate.size() && estimate[j + 1].t_s <= r.t_s) ++j;
    size_t best = j;
    if (j + 1 < estimate.size() &&
        std::abs(estimate[j + 1].t_s - r.t_s) < std::abs(estimate[j].t_s - r.t_s))
      best = j + 1;
    if (std::abs(estimate[best].t_s - r.t_s) <= max_dt_s)
      pairs.push_back({r.t_s, estimate[best].pose, r.pose});
  }
  return pairs;
}

TrajectoryAte trajectory_ate(const std::vector<TrajectoryPair>& pairs) {
  TrajectoryAte out;
  out.pairs = static_cast<int>(pairs.size());
  if (pairs.empty()) return out;
  std::vector<Eigen::Vector2d> from, to;
  from.reserve(pairs.size());
  to.reserve(pairs.size());
  for (const TrajectoryPair& p : pairs) {
    from.push_back(p.estimate.translation());
    to.push_back(p.reference.translation());
  }
  out.transform = fit_rigid_2d(from, to);
  double sq = 0.0, sum = 0.0, hsq = 0.0;
  for (const TrajectoryPair& p : pairs) {
    const Pose2 moved = out.transform * p.estimate;
    const double e = (moved.translation() - p.reference.translation()).norm();
    const double h = angle_diff(moved.theta, p.reference.theta);
    sq += e * e;
    sum += e;
    hsq += h * h;
    out.max_m = std::max(out.max_m, e);
  }
  const double n = static_cast<double>(pairs.size());
  out.ate_m = std::sqrt(sq / n);
  out.mean_m = sum / n;
  out.heading_rmse_rad = std::sqrt(hsq / n);
  return out;
}

}  // namespace parkmap
