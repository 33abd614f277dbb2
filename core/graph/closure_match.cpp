#include "core/graph/closure_match.h"

#include <algorithm>

#include "core/scanmatch/correlative_search.h"
#include "core/scanmatch/local_submap.h"
#include "core/scanmatch/scan_matcher.h"

namespace parkmap {

std::vector<double> travel_along(const std::vector<Pose2>& poses) {
  std::vector<double> travel(poses.size(), 0.0);
  for (size_t i = 1; i < poses.size(); ++i)
    travel[i] = travel[i - 1] + (poses[i].translation() - poses[i - 1].translation()).norm();
  return travel;
}

ClosureMatch match_closure(const std::vector<std::shared_ptr<const ScanPoints>>& points,
                           const std::vector<Pose2>& poses, const std::vector<double>& travel,
                           int from, int to, double max_submap_travel_m,
                           const ScanMatchOptions& window, const ScanMatchOptions& scanmatch,
                           const LoopClosureOptions& o, ClosureSubmapCache* cache) {
  ClosureMatch out;
  const int n = static_cast<int>(poses.size());
  ScanMatchOptions m = window;
  // The submap's matching grid must hold all of the candidate's scans (local_submap.h), and
  // its second grid, which starts half way to take over from the first, is never used here:
  // with twice the scans it never starts (a third less stamping, the same matching grid).
  m.submap_scans = 2 * std::max(2, o.submap_steps + 1);
  const int half = o.submap_steps / 2;
  const int k0 = std::max(0, from - half), k1 = std::min(n - 1, from + half);
  std::vector<int> steps;
  for (int k = k0; k <= k1; ++k) {
    const size_t kk = static_cast<size_t>(k);
    if (points[kk] && travel[kk] <= max_submap_travel_m) steps.push_back(k);
  }
  ClosureSubmapCache local;
  ClosureSubmapCache& kept = cache ? *cache : local;
  if (!kept.submap || kept.steps != steps) {
    kept.steps = steps;
    kept.submap = std::make_unique<LocalSubmap>(m);
    // The grid is sized once for all of them.
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (int k : steps) {
      const PoseFrame frame(poses[static_cast<size_t>(k)]);
      for (const SurfacePolyline& line : points[static_cast<size_t>(k)]->outline)
        for (const Eigen::Vector2d& p : line) {
          const Eigen::Vector2d w = frame.transform(p);
          lo = lo.cwiseMin(w);
          hi = hi.cwiseMax(w);
        }
    }
    if (lo.x() <= hi.x()) kept.submap->reserve(lo, hi);
    for (int k : steps)
      kept.submap->insert(*points[static_cast<size_t>(k)], poses[static_cast<size_t>(k)]);
  }
  const LocalSubmap& submap = *kept.submap;
  if (submap.empty()) return out;
  out.tried = true;
  const ScanMatchResult r = ScanMatcher(m).match(*points[static_cast<size_t>(to)],
                                                 poses[static_cast<size_t>(to)], submap);
  out.score = r.score;
  switch (r.status) {
    case ScanMatchStatus::kTooFewPoints:
    case ScanMatchStatus::kEmptySubmap:
      out.reason = "too_few_points";
      return out;
    case ScanMatchStatus::kLowScore:
      out.reason = "low_score";
      return out;
    case ScanMatchStatus::kDegenerate:
      out.reason = "degenerate";
      return out;
    case ScanMatchStatus::kAccepted:
      break;
  }
  if (r.score < o.min_score) {
    out.reason = "low_score";
    return out;
  }
  // Uniqueness: the best pose around this one at least ambiguity_distance_m from it. Only an
  // alternative above max_ambiguity of the match refuses it, so the search starts there (one
  // below it scores 0, which decides the same).
  ScanMatchOptions away = m;
  away.linear_search_window_m = o.ambiguity_window_m;
  away.search_floor_score = o.max_ambiguity * r.search_score;
  const auto alternative = [&](bool first_above_floor) {
    return correlative_search_away(submap.grid(), points[static_cast<size_t>(to)]->matched, r.pose,
                                   away, r.pose.translation(), o.ambiguity_distance_m,
                                   first_above_floor)
               .score /
           r.search_score;
  };
  // Whether any alternative scores above the floor decides; the best one is sought only where
  // the first found is not above max_ambiguity after the division (a rounding case).
  double ratio = 1.0;
  if (r.search_score > 0.0) {
    ratio = alternative(true);
    if (ratio > 0.0 && ratio <= o.max_ambiguity) ratio = alternative(false);
  }
  if (ratio > o.max_ambiguity) {
    out.reason = "ambiguous";
    return out;
  }
  LoopClosure c;
  c.from = from;
  c.to = to;
  const Pose2& pose_from = poses[static_cast<size_t>(from)];
  c.measured = pose_from.between(r.pose);
  c.covariance = match_motion_covariance(r, pose_from, scanmatch);
  c.score = r.score;
  c.ambiguity = ratio;
  out.closure = c;
  return out;
}

std::vector<LoopClosure> confirmed_closures(const std::vector<LoopClosure>& closures,
                                            const std::vector<Pose2>& poses,
                                            const std::vector<double>& travel,
                                            const LoopClosureOptions& o,
                                            std::vector<LoopCandidate>& refused) {
  if (o.confirm_travel_m <= 0.0) return closures;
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
  std::vector<LoopClosure> kept;
  for (const LoopClosure& a : closures) {
    const bool ok = std::any_of(closures.begin(), closures.end(), [&](const LoopClosure& b) {
      // Both corrections applied to a's newer pose: the same place within confirm_m.
      const Eigen::Vector2d q = poses[static_cast<size_t>(a.to)].translation();
      return &a != &b && near(a.from, b.from) && near(a.to, b.to) &&
             (correction(a).transform(q) - correction(b).transform(q)).norm() <= o.confirm_m;
    });
    if (ok) {
      kept.push_back(a);
    } else {
      refused.push_back({a.from, a.to, -1, -1, a.score, "unconfirmed"});
    }
  }
  return kept;
}

}  // namespace parkmap
