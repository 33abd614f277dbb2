#include "core/graph/loop_closure.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "core/graph/closure_match.h"

namespace parkmap {

LoopClosureSearch find_loop_closures(const std::vector<std::shared_ptr<const ScanPoints>>& points,
                                     const std::vector<Pose2>& poses,
                                     const ScanMatchOptions& scanmatch, const LoopClosureOptions& o,
                                     const std::vector<LoopClosure>& known) {
  const auto t0 = std::chrono::steady_clock::now();
  LoopClosureSearch out;
  const size_t n = poses.size();
  if (!o.enabled || points.size() != n || n < 2) return out;
  // Travel along the estimate: a closure joins steps far apart in travel, near in space.
  const std::vector<double> travel = travel_along(poses);
  ScanMatchOptions m = scanmatch;
  m.linear_search_window_m = o.search_window_m;
  m.angular_search_window_rad = o.search_window_rad;
  m.search_floor_score = o.search_floor_score;
  const auto grown = [&](double base_m, double gap_m) {
    return std::max(base_m, std::min(o.max_window_m, base_m + o.window_growth * gap_m));
  };
  // A step closed before (an earlier round) is not searched again.
  std::set<int> done;
  for (const LoopClosure& c : known) done.insert(c.to);
  double next_try_m = 0.0;
  ClosureSubmapCache cache;  // neighbouring candidates often share their submap
  for (size_t i = 0; i < n; ++i) {
    if (travel[i] < next_try_m || !points[i] || done.count(static_cast<int>(i))) continue;
    next_try_m = travel[i] + o.every_m;
    // The nearest older step within the (grown) radius, nearness measured in radii.
    int best = -1;
    double best_q = 1.0;
    for (size_t j = 0; j < i && travel[i] - travel[j] >= o.min_travel_m; ++j) {
      const double r = grown(o.candidate_radius_m, travel[i] - travel[j]);
      const double q = (poses[j].translation() - poses[i].translation()).squaredNorm() / (r * r);
      if (q < best_q) best_q = q, best = static_cast<int>(j);
    }
    if (best < 0) continue;
    ScanMatchOptions window = m;
    window.linear_search_window_m =
        grown(o.search_window_m, travel[i] - travel[static_cast<size_t>(best)]);
    const ClosureMatch c =
        match_closure(points, poses, travel, best, static_cast<int>(i),
                      travel[i] - 0.5 * o.min_travel_m, window, scanmatch, o, &cache);
    if (!c.tried) continue;
    ++out.candidates;
    if (!c.closure) {
      out.refused.push_back({best, static_cast<int>(i), -1, -1, c.score, c.reason});
      continue;
    }
    out.accepted.push_back(*c.closure);
    next_try_m = travel[i] + std::max(o.every_m, o.after_closure_m);
  }
  out.accepted = confirmed_closures(out.accepted, poses, travel, o, out.refused);
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace parkmap
