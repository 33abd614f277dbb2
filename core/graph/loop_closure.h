#pragma once
// Loop-closure detection by scan-to-submap matching (issue 18, beyond the paper): each step's
// scan against a submap of the scans of an older step it has come back to, built at their
// estimated poses, searched over a window that covers the path's drift; accepted with a score
// threshold and a uniqueness test against the aliasing of repeating rows (the second-best match
// a bay away must score clearly worse). Frames: poses in the world frame, points in the robot
// frame. Pure function of its inputs.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/graph/loop_closure_options.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

struct LoopClosure {
  int from = 0;                          // the older step
  int to = 0;                            // the newer step
  int64_t from_scan = -1, to_scan = -1;  // their scans in the log (set by the pipeline)
  Pose2 measured;                        // pose of `to` in the frame of `from`
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();  // of measured, from's frame
  double score = 0.0;                                        // refined match score
  double ambiguity = 0.0;  // second-best / best search score (0: none above loop.max_ambiguity)
  bool long_link = false;  // a long link (long_links.h), not a return to an older place
};

// A candidate the search refused (or the graph dropped), for drawing.
struct LoopCandidate {
  int from = 0;                          // the older step (its submap's centre)
  int to = 0;                            // the newer step
  int64_t from_scan = -1, to_scan = -1;  // their scans in the log (set by the pipeline)
  double score = 0.0;                    // refined match score (0 when nothing was matched)
  // Why (LoopClosureSearch::kReasons): "low_score" (score below min_score, or too few points
  // near surfaces), "ambiguous" (the second-best match scores too close), "degenerate" (the
  // geometry leaves a direction unconstrained), "too_few_points" (the scan has too few usable
  // returns), "unconfirmed" (no other closure implies the same correction), "inconsistent"
  // (dropped by the graph; added by the pipeline).
  const char* reason = "";
};

struct LoopClosureSearch {
  static constexpr std::array<const char*, 6> kReasons = {
      "low_score", "ambiguous", "degenerate", "too_few_points", "unconfirmed", "inconsistent"};

  std::vector<LoopClosure> accepted;
  int candidates = 0;                  // matches tried
  double ms = 0.0;                     // time of the search
  std::vector<LoopCandidate> refused;  // each refusal, in search order

  // The refusals for `reason` (one of kReasons).
  int refused_for(std::string_view reason) const {
    return static_cast<int>(
        std::count_if(refused.begin(), refused.end(),
                      [&](const LoopCandidate& c) { return c.reason == reason; }));
  }
  // Adds another search's candidates, time and refusals (not its closures).
  void merge(const LoopClosureSearch& o) {
    candidates += o.candidates;
    ms += o.ms;
    refused.insert(refused.end(), o.refused.begin(), o.refused.end());
  }
};

// steps: each step's scan points (null: no scan kept) and `poses`, the estimate of its robot
// pose, one per step. Steps closed by a closure in `known` (its `to`) are not searched again.
LoopClosureSearch find_loop_closures(const std::vector<std::shared_ptr<const ScanPoints>>& points,
                                     const std::vector<Pose2>& poses,
                                     const ScanMatchOptions& scanmatch,
                                     const LoopClosureOptions& options,
                                     const std::vector<LoopClosure>& known = {});

}  // namespace parkmap
