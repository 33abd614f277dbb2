#include "core/graph/long_links.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/geometry/angle.h"
#include "core/graph/closure_match.h"

namespace parkmap {

LoopClosureSearch find_long_links(const std::vector<std::shared_ptr<const ScanPoints>>& points,
                                  const std::vector<Pose2>& poses,
                                  const ScanMatchOptions& scanmatch, const LoopClosureOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  LoopClosureSearch out;
  const size_t n = poses.size();
  if (!o.enabled || o.long_link_travel_m <= 0.0 || points.size() != n || n < 2) return out;
  const std::vector<double> travel = travel_along(poses);
  ScanMatchOptions window = scanmatch;
  window.linear_search_window_m = o.long_link_window_m;
  window.angular_search_window_rad = o.long_link_window_rad;
  window.search_floor_score = o.search_floor_score;
  double next_try_m = o.long_link_travel_m;
  ClosureSubmapCache cache;  // neighbouring candidates often share their submap
  size_t j = 0;              // the older step: the last one at least long_link_travel_m back
  for (size_t i = 1; i < n; ++i) {
    if (travel[i] < next_try_m || !points[i]) continue;
    next_try_m = travel[i] + o.long_link_every_m;
    while (j + 1 < i && travel[i] - travel[j + 1] >= o.long_link_travel_m) ++j;
    if (travel[i] - travel[j] < o.long_link_travel_m) continue;
    // The turn between the two: the largest heading change from j's on the way.
    double turn = 0.0;
    for (size_t k = j + 1; k <= i; ++k)
      turn = std::max(turn, std::abs(normalize_angle(poses[k].theta - poses[j].theta)));
    if (turn > o.long_link_max_turn_rad) continue;
    // The submap: the older step's neighbours, none of the last half of the way here (those
    // are the scan links' part).
    const ClosureMatch c =
        match_closure(points, poses, travel, static_cast<int>(j), static_cast<int>(i),
                      travel[i] - 0.5 * o.long_link_travel_m, window, scanmatch, o, &cache);
    if (!c.tried) continue;
    ++out.candidates;
    if (c.closure) {
      out.accepted.push_back(*c.closure);
      out.accepted.back().covariance *= o.long_link_covariance_scale;
    } else {
      out.refused.push_back({static_cast<int>(j), static_cast<int>(i), -1, -1, c.score, c.reason});
    }
  }
  out.accepted = confirmed_closures(out.accepted, poses, travel, o, out.refused);
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace parkmap
