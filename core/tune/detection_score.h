#pragma once
// Detection scored against truth for a tune (issue 21): the logs are read once, the truth placed
// in each scan's sensor frame once, and each trial only detects and counts. The counts are those
// of `parkmap eval-detect` (core/detection/detection_eval.h), pooled over every log.
#include <functional>
#include <string>
#include <vector>

#include "core/detection/detection_eval.h"
#include "core/io/scan_source.h"
#include "core/pipeline/params.h"
#include "core/sim/truth.h"

namespace parkmap {

// One log with its truth, ready to score.
struct DetectionCase {
  std::string name;                                // the log, for reports
  std::vector<LaserScan> scans;                    // every `every`-th scan of the log
  std::vector<std::vector<OrientedBox>> vehicles;  // per scan: the truth in its sensor frame
  std::vector<std::vector<bool>> seen;             // per scan: which of them it sees
};

// Reads every `every`-th record of `source` (>= 1). Throws InputError naming `truth_name` when
// the truth has no pose at a scan's time, or the source has no scan.
DetectionCase make_detection_case(ScanSource& source, const Truth& truth,
                                  const std::string& truth_name, int every = 1,
                                  const DetectionMatchOptions& match = {});

// Runs the detector with `params` on every scan of every case and returns the counts, pooled.
// The scans are shared out to `jobs` threads (one detector each); the counts do not depend on
// `jobs`. When `stop` returns true (polled between scans, from every thread) the threads finish
// their current scan and the partial counts are returned (the caller discards them). Thread-safe
// for concurrent calls on the same cases.
DetectionEval score_detection(const std::vector<DetectionCase>& cases, const Params& params,
                              int jobs, const std::function<bool()>& stop = {},
                              const DetectionMatchOptions& match = {});

// The tune's objective: F1 of precision and recall, less `floor_penalty` times the shortfall of
// precision below `precision_floor` (a soft floor: a trial below it ranks as if its F1 were
// that much lower).
struct TuneObjectiveOptions {
  double precision_floor = 0.97;
  double floor_penalty = 1.0;
  // slam and all only (tune_evaluator.h): less this x the trajectory RMSE in metres, so that
  // of two maps alike within the match tolerance (0.5 m) the one on the better path wins.
  double trajectory_weight_per_m = 0.1;
};
double f1_score(double precision, double recall);
double tune_objective(double precision, double recall, const TuneObjectiveOptions& options);

}  // namespace parkmap
