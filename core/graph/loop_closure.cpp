#include "core/graph/loop_closure.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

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
  ScanMatchOptions ambiguity = m;
  ambiguity.linear_search_window_m = o.ambiguity_window_m;
  const auto grown = [&](double base_m, double gap_m) {
    return std::max(base_m, std::min(o.max_window_m, base_m + o.window_growth * gap_m));
  };
  // A step closed before (an earlier round) is not searched again.
  std::set<int> done;
  for (const LoopClosure& c : known) done.insert(c.to);
  double next_try_m = 0.0;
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
    ScanMatchOptions window = m;
    window.linear_search_window_m =
        grown(o.search_window_m, travel[i] - travel[static_cast<size_t>(best)]);
    window.search_floor_score = o.search_floor_score;
    const ScanMatchResult r = ScanMatcher(window).match(*points[i], poses[i], submap);
    const auto refuse = [&](const char* reason) {
      out.refused.push_back({best, static_cast<int>(i), -1, -1, r.score, reason});
    };
    switch (r.status) {
      case ScanMatchStatus::kTooFewPoints:
      case ScanMatchStatus::kEmptySubmap:
        refuse("too_few_points");
        continue;
      case ScanMatchStatus::kLowScore:
        refuse("low_score");
        continue;
      case ScanMatchStatus::kDegenerate:
        refuse("degenerate");
        continue;
      case ScanMatchStatus::kAccepted:
        break;
    }
    if (r.score < o.min_score) {
      refuse("low_score");
      continue;
    }
    // Uniqueness: the best pose around this one at least ambiguity_distance_m from it. Only an
    // alternative above max_ambiguity of the match refuses it, so the search starts there (one
    // below it scores 0, which decides the same).
    ScanMatchOptions away = ambiguity;
    away.search_floor_score = o.max_ambiguity * r.search_score;
    const SearchResult alt =
        correlative_search_away(submap.grid(), points[i]->matched, r.pose, away,
                                r.pose.translation(), o.ambiguity_distance_m);
    const double ratio = r.search_score > 0.0 ? alt.score / r.search_score : 1.0;
    if (ratio > o.max_ambiguity) {
      refuse("ambiguous");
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
    next_try_m = travel[i] + std::max(o.every_m, o.after_closure_m);
  }
  if (o.confirm_travel_m > 0.0) {
    const auto near = [&](int a, int b) {
      return std::abs(travel[static_cast<size_t>(a)] - travel[static_cast<size_t>(b)]) <=
             o.confirm_travel_m;
    };
    // The correction each closure implies, a rigid motion of the estimate: the one that moves
    // its newer pose where the closure puts it, from its older one.
    const auto correction = [&](const LoopClosure& c) {
      return (poses[static_cast<size_t>(c.from)] * c.measured) *
             poses[static_cast<size_t>(c.to)].inverse();
    };
    std::vector<LoopClosure> confirmed;
    for (const LoopClosure& a : out.accepted) {
      const bool ok =
          std::any_of(out.accepted.begin(), out.accepted.end(), [&](const LoopClosure& b) {
            // Both corrections applied to a's newer pose: the same place within confirm_m.
            const Eigen::Vector2d q = poses[static_cast<size_t>(a.to)].translation();
            return &a != &b && near(a.from, b.from) && near(a.to, b.to) &&
                   (correction(a).transform(q) - correction(b).transform(q)).norm() <= o.confirm_m;
          });
      if (ok) {
        confirmed.push_back(a);
      } else {
        out.refused.push_back({a.from, a.to, -1, -1, a.score, "unconfirmed"});
      }
    }
    out.accepted = std::move(confirmed);
  }
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace parkmap
