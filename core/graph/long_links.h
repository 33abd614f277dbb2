#pragma once
// Long links (beyond the paper, issue 17's straight street): each step's scan matched against
// the scans of the step about loop.long_link_travel_m of travel back, where the scan links of
// consecutive steps leave the heading to a random walk. On a straight street between facades
// the laser sees the same facades and kerb from 10 m further on; the vehicles cannot hold the
// heading there (their own poses are free, so a slow bend of the path and the row of cars
// together costs almost nothing), and the path bent by up to 1.4 deg over 90 m (straight-street
// seed 1: 1.11 m RMSE). The search window is small (loop.long_link_window_m,
// long_link_window_rad): over 10 m the motion factors' path is good to a few centimetres, so a
// match one bay (2.5 m) off cannot be found by construction, not only refused by the
// uniqueness test. Accepted links are loop closures to the pose graph (the same factor, loss
// and consistency check). Pure function of its inputs.
#include <memory>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/graph/loop_closure.h"
#include "core/graph/loop_closure_options.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

// `points`, `poses`: as find_loop_closures. Tries a step every loop.long_link_every_m of
// travel; none when loop.long_link_travel_m is 0 or loop.enabled is false.
LoopClosureSearch find_long_links(const std::vector<std::shared_ptr<const ScanPoints>>& points,
                                  const std::vector<Pose2>& poses,
                                  const ScanMatchOptions& scanmatch,
                                  const LoopClosureOptions& options);

}  // namespace parkmap
