#include "core/graph/loop_closure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <utility>

#include "core/scanmatch/correlative_search.h"
#include "core/scanmatch/local_submap.h"
#include "core/scanmatch/scan_matcher.h"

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
  std::vector<double> travel(n, 0.0);
  for (size_t i = 1; i < n; ++i)
    travel[i] = travel[i - 1] + (poses[i].translation() - poses[i - 1].translation()).norm();
  ScanMatchOptions m = scanmatch;
  m.linear_search_window_m = o.search_window_m;
  m.angular_search_window_rad = o.search_window_rad;
  // The submap's matching grid must hold all of the candidate's scans (local_submap.h).
  m.submap_scans = std::max(2, o.submap_steps + 1);
  const ScanMatcher matcher(m);
  ScanMatchOptions ambiguity = m;
  ambiguity.linear_search_window_m = o.ambiguity_window_m;
  std::set<std::pair<int, int>> done;
  for (const LoopClosure& c : known) done.insert({c.from, c.to});
  const double r2 = o.candidate_radius_m * o.candidate_radius_m;
  const size_t every = static_cast<size_t>(std::max(1, o.every_steps));
  for (size_t i = 0; i < n; i += every) {
    if (!points[i]) continue;
    int best = -1;
    double best_d2 = r2;
    for (size_t j = 0; j < i && travel[i] - travel[j] >= o.min_travel_m; ++j) {
      const double d2 = (poses[j].translation() - poses[i].translation()).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(j);
    }
    if (best < 0 || done.count({best, static_cast<int>(i)})) continue;
    LocalSubmap submap(m);
    const int half = o.submap_steps / 2;
    for (int k = std::max(0, best - half); k <= best + half && k < static_cast<int>(n); ++k) {
      const size_t kk = static_cast<size_t>(k);
      // Only scans old enough to be the place come back to, not the way here.
      if (points[kk] && travel[i] - travel[kk] >= 0.5 * o.min_travel_m)
        submap.insert(*points[kk], poses[kk]);
    }
    if (submap.empty()) continue;
    ++out.candidates;
    const ScanMatchResult r = matcher.match(*points[i], poses[i], submap);
    switch (r.status) {
      case ScanMatchStatus::kTooFewPoints:
      case ScanMatchStatus::kEmptySubmap:
        ++out.too_few_points;
        continue;
      case ScanMatchStatus::kLowScore:
        ++out.low_score;
        continue;
      case ScanMatchStatus::kDegenerate:
        ++out.degenerate;
        continue;
      case ScanMatchStatus::kAccepted:
        break;
    }
    if (r.score < o.min_score) {
      ++out.low_score;
      continue;
    }
    // Uniqueness: the best pose around this one at least ambiguity_distance_m from it.
    const SearchResult alt =
        correlative_search_away(submap.grid(), points[i]->matched, r.pose, ambiguity,
                                r.pose.translation(), o.ambiguity_distance_m);
    const double ratio = r.search_score > 0.0 ? alt.score / r.search_score : 1.0;
    if (ratio > o.max_ambiguity) {
      ++out.ambiguous;
      continue;
    }
    LoopClosure c;
    c.from = best;
    c.to = static_cast<int>(i);
    const Pose2& from = poses[static_cast<size_t>(best)];
    c.measured = from.between(r.pose);
    c.covariance = match_motion_covariance(r, from, scanmatch);
    c.score = r.score;
    c.ambiguity = ratio;
    out.accepted.push_back(c);
  }
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace parkmap
