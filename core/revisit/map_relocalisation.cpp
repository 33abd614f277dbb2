#include "core/revisit/map_relocalisation.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/geometry/angle.h"
#include "core/scanmatch/correlative_search.h"
#include "core/scanmatch/scan_matcher.h"

namespace parkmap {
namespace {

// The kept returns of the steps within `span_m` of travel from the first, in the first step's
// robot frame, thinned to one per `spacing` cell: one scan may be ambiguous in a car park, the
// start's surroundings seen from several places much less.
std::vector<Eigen::Vector2d> start_points(const RefinementSteps& steps,
                                          const std::vector<Pose2>& path, double span_m,
                                          int max_points) {
  std::vector<Eigen::Vector2d> all;
  double travel = 0.0;
  const Pose2 to_first = path[0].inverse();
  for (size_t i = 0; i < steps.size() && travel <= span_m; ++i) {
    if (i > 0) travel += (path[i].translation() - path[i - 1].translation()).norm();
    if (!steps[i]->scan_points) continue;
    const Pose2 t = to_first * path[i];
    for (const Eigen::Vector2d& p : steps[i]->scan_points->matched) all.push_back(t.transform(p));
  }
  if (static_cast<int>(all.size()) <= max_points) return all;
  std::vector<Eigen::Vector2d> kept;
  const double stride = static_cast<double>(all.size()) / max_points;
  for (int k = 0; k < max_points; ++k) kept.push_back(all[static_cast<size_t>(k * stride)]);
  return kept;
}

// The start's points are thinned to this many: the search scores each at every lattice pose
// (150 of a 15 m drive are ~1 per 0.3 m of surface, plenty to tell places apart).
constexpr int kMaxPoints = 150;

}  // namespace

Relocalisation relocalise(const RefinementSteps& steps, const std::vector<Pose2>& path,
                          const SavedMapStructure& saved, const ScanMatchOptions& options,
                          const MapLocalisationOptions& r) {
  Relocalisation out;
  if (steps.empty() || steps.size() != path.size()) {
    out.refused = "too few points";
    return out;
  }
  ScanPoints points;
  points.matched = start_points(steps, path, r.relocalise_span_m, kMaxPoints);
  points.returns = points.matched;
  if (static_cast<int>(points.matched.size()) < options.min_points) {
    out.refused = "too few points";
    return out;
  }
  // The window: the whole grid around its centre, every heading.
  const DistanceGrid& grid = saved.structure.grid();
  const Eigen::Vector2d lo = grid.origin_m();
  const Eigen::Vector2d hi =
      lo + grid.resolution_m() * Eigen::Vector2d(grid.width(), grid.height());
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  ScanMatchOptions wide = options;
  wide.linear_search_window_m = 0.5 * std::max(hi.x() - lo.x(), hi.y() - lo.y());
  wide.angular_search_window_rad = kPi;
  // Headings two matcher steps apart: the refinement below recovers the last degree, and the
  // whole-map search costs in proportion to the headings tried.
  wide.angular_search_step_rad = 2.0 * options.angular_search_step_rad;
  // Only poses explaining more than half the points are worth descending to.
  wide.search_floor_score = 0.5 * r.relocalise_min_score;
  const Pose2 guess(centre.x(), centre.y(), 0.0);
  const SearchResult best = correlative_search(grid, points.matched, guess, wide);
  if (best.score <= 0.0) {
    out.refused = "low score";
    return out;
  }
  // Refined from the lattice pose with the matcher's own window.
  const ScanMatchResult m = ScanMatcher(options).match(points, best.pose, saved.structure);
  out.pose = m.pose;
  out.score = m.score;
  // The best alternative at least relocalise_separation_m away, refined like the match: both
  // are then compared at their refined scores (the lattice's, 2 degrees apart, can favour either).
  wide.search_floor_score = r.relocalise_max_ambiguity * r.relocalise_max_ambiguity * best.score;
  const SearchResult other = correlative_search_away(
      grid, points.matched, guess, wide, best.pose.translation(), r.relocalise_separation_m);
  if (other.score > 0.0) {
    const ScanMatchResult o = ScanMatcher(options).match(points, other.pose, saved.structure);
    const bool apart =
        (o.pose.translation() - m.pose.translation()).norm() >= r.relocalise_separation_m;
    out.alternative = o.pose;
    out.alternative_score = apart ? o.score : 0.0;
    // Refined, the alternative explains more: it is the match (and the first the alternative).
    if (apart && o.score > out.score) {
      std::swap(out.pose, out.alternative);
      std::swap(out.score, out.alternative_score);
    }
  }
  if (out.score < r.relocalise_min_score) {
    out.refused = "low score";
    return out;
  }
  if (out.alternative_score > r.relocalise_max_ambiguity * out.score) {
    out.refused = "ambiguous";
    return out;
  }
  out.found = true;
  return out;
}

}  // namespace parkmap
