#pragma once
// One closure candidate matched (issue 18): a step's scan against the submap of the scans of
// the steps around an older one, placed at their estimated poses; accepted with a score
// threshold and the uniqueness test of loop_closure.h. Shared by the loop-closure search and
// the long links (long_links.h). Frames: poses in the world frame, points in the robot frame.
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/graph/loop_closure.h"
#include "core/graph/loop_closure_options.h"
#include "core/scanmatch/local_submap.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

struct ClosureMatch {
  bool tried = false;                  // false: the submap was empty, nothing was matched
  std::optional<LoopClosure> closure;  // accepted
  const char* reason = "";             // else why not (LoopClosureSearch::kReasons)
  double score = 0.0;                  // refined match score
};

// The submap of the last candidate matched, kept for the next one: neighbouring candidates
// often share their older step (long links are tried every 0.5 m of travel, about a step), and
// the same steps' scans at the same poses give the same submap, built again for nothing. Valid
// for one set of points and poses: one per search.
struct ClosureSubmapCache {
  std::vector<int> steps;               // the steps whose scans `submap` holds, in order
  std::unique_ptr<LocalSubmap> submap;  // null: nothing kept yet
};

// Step `to`'s scan against the steps within options.submap_steps / 2 of `from` whose travel is
// at most `max_submap_travel_m` (the place come back to, not the way here). `window`: the
// matcher's options with the search window of this kind of candidate; `scanmatch`: the
// options the covariance is scaled by (match_motion_covariance). `travel`: each step's travel.
// `cache` (optional): reused when it holds this candidate's submap, else rebuilt; the result is
// the same either way.
ClosureMatch match_closure(const std::vector<std::shared_ptr<const ScanPoints>>& points,
                           const std::vector<Pose2>& poses, const std::vector<double>& travel,
                           int from, int to, double max_submap_travel_m,
                           const ScanMatchOptions& window, const ScanMatchOptions& scanmatch,
                           const LoopClosureOptions& options, ClosureSubmapCache* cache = nullptr);

// Each step's travel along `poses` from the first (m).
std::vector<double> travel_along(const std::vector<Pose2>& poses);

// Keeps the closures another one confirms (loop.confirm_travel_m, confirm_m: both of their
// steps near in travel, the same rigid correction of the estimate within confirm_m); the others
// are appended to `refused` as "unconfirmed". Off when confirm_travel_m is 0.
std::vector<LoopClosure> confirmed_closures(const std::vector<LoopClosure>& closures,
                                            const std::vector<Pose2>& poses,
                                            const std::vector<double>& travel,
                                            const LoopClosureOptions& options,
                                            std::vector<LoopCandidate>& refused);

}  // namespace parkmap
