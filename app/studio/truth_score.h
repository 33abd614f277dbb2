#pragma once
// One scan's vehicle detection scored against a ground truth (the simulator's truth.json or a
// hand-labelled one), with the definitions and code of `parkmap eval-detect`
// (core/detection/detection_eval.h): stage 1 = every histogram peak, stage 2 = the accepted
// hypotheses; a truth vehicle counts for recall in a scan that sees it. Summing the scans'
// StageStats gives eval-detect's totals. Pure functions over values, thread-safe.
#include <optional>
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/detection_eval.h"
#include "core/scan/laser_scan.h"
#include "core/sim/truth.h"

namespace parkmap::studio {

struct ScanScore {
  DetectionEval eval;                 // this scan alone (eval.scans == 1)
  std::vector<OrientedBox> vehicles;  // the truth vehicles in the scan's sensor frame
  DetectionErrors errors;             // stage 2: matches, misses (seen), false acceptances
};

// Scores `detection` of `scan` (sensor frame); nullopt when the truth has no robot pose near
// the scan's time (as eval-detect, which stops there with an error).
std::optional<ScanScore> score_scan(const Truth& truth, const LaserScan& scan,
                                    const Detection& detection,
                                    const DetectionMatchOptions& options = {});

// The distance (m) from `p`'s position to the truth robot position at p.t_s, or -1 when the
// truth has no pose then. The pipeline's world frame and the truth's are one (both are the
// first scan's pose, DESIGN.md), so no alignment is fitted: the error includes the drift.
double position_error_m(const Truth& truth, const TimedPose& p);

}  // namespace parkmap::studio
