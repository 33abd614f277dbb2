#include "core/mapping/map_eval.h"

#include <algorithm>
#include <cmath>

#include "core/detection/detection_eval.h"

namespace parkmap {

MapEval evaluate_map(const std::vector<MapVehicle>& map, const std::vector<OrientedBox>& truth,
                     const std::vector<bool>& considered, const MapEvalOptions& o) {
  MapEval e;
  e.map_vehicles = static_cast<int>(map.size());
  e.truth_vehicles = static_cast<int>(truth.size());
  auto counts = [&](size_t i) { return considered.empty() || considered[i]; };
  for (size_t i = 0; i < truth.size(); ++i) e.truth_considered += counts(i) ? 1 : 0;
  struct Pair {
    double d;
    size_t m, t;
  };
  std::vector<Pair> pairs;
  for (size_t m = 0; m < map.size(); ++m) {
    for (size_t t = 0; t < truth.size(); ++t) {
      const double d = (map[m].pose.translation() - truth[t].pose.translation()).norm();
      const double da = std::abs(axis_diff(map[m].pose.theta, truth[t].pose.theta));
      if (d <= o.centre_tolerance_m && da <= o.axis_tolerance_rad) pairs.push_back({d, m, t});
    }
  }
  // One-to-one, nearest first.
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) {
    return a.d < b.d || (a.d == b.d && (a.m < b.m || (a.m == b.m && a.t < b.t)));
  });
  std::vector<bool> map_used(map.size(), false), truth_used(truth.size(), false);
  double se = 0.0, sa = 0.0;
  for (const Pair& p : pairs) {
    if (map_used[p.m] || truth_used[p.t]) continue;
    map_used[p.m] = truth_used[p.t] = true;
    ++e.matched;
    e.pairs.emplace_back(static_cast<int>(p.m), static_cast<int>(p.t));
    e.matched_considered += counts(p.t) ? 1 : 0;
    se += p.d * p.d;
    const double da = axis_diff(map[p.m].pose.theta, truth[p.t].pose.theta);
    sa += da * da;
  }
  if (e.matched > 0) {
    e.centre_rmse_m = std::sqrt(se / e.matched);
    e.axis_rmse_rad = std::sqrt(sa / e.matched);
  }
  return e;
}

TrajectoryEval evaluate_trajectory(const Trajectory& estimate, const Trajectory& truth) {
  TrajectoryEval e;
  if (truth.empty()) return e;
  double se = 0.0, sh = 0.0;
  size_t j = 0;  // both are in time order: walk the truth along
  for (const TimedPose& p : estimate) {
    if (p.t_s < truth.front().t_s - 1e-9 || p.t_s > truth.back().t_s + 1e-9) continue;
    while (j + 1 < truth.size() && truth[j + 1].t_s <= p.t_s) ++j;
    Pose2 ref = truth[j].pose;
    if (j + 1 < truth.size() && truth[j + 1].t_s > truth[j].t_s && p.t_s > truth[j].t_s) {
      const double a = (p.t_s - truth[j].t_s) / (truth[j + 1].t_s - truth[j].t_s);
      const Pose2& b = truth[j + 1].pose;
      ref = Pose2(ref.x + a * (b.x - ref.x), ref.y + a * (b.y - ref.y),
                  ref.theta + a * angle_diff(b.theta, ref.theta));
    }
    const double d = std::hypot(p.pose.x - ref.x, p.pose.y - ref.y);
    const double dh = angle_diff(p.pose.theta, ref.theta);
    se += d * d;
    sh += dh * dh;
    e.max_m = std::max(e.max_m, d);
    ++e.poses;
  }
  if (e.poses > 0) {
    e.rmse_m = std::sqrt(se / e.poses);
    e.heading_rmse_rad = std::sqrt(sh / e.poses);
  }
  return e;
}

void count_seen(const LaserScan& scan, const Pose2& robot_pose,
                const std::vector<OrientedBox>& truth, std::vector<int>& seen_scans) {
  seen_scans.resize(truth.size(), 0);
  const auto local = vehicles_in_sensor_frame(truth, robot_pose, scan.sensor_in_robot);
  const auto seen = seen_vehicles(scan, local, DetectionMatchOptions{});
  for (size_t i = 0; i < seen.size(); ++i) seen_scans[i] += seen[i] ? 1 : 0;
}

}  // namespace parkmap
