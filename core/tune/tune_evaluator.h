#pragma once
// Scores a Params against logs with truth for a tune (issue 21). The objective depends on what
// is tuned:
//   - detection: stage-2 detection per scan, as `parkmap eval-detect` counts it, pooled over the
//     logs (detection_score.h);
//   - slam, all: the final map, as `parkmap eval --log` counts it (map_eval.h; recall over the
//     truth vehicles seen from two sides in two scans), pooled over the logs (mapping_score.h).
// Either way the value is tune_objective(precision, recall): F1 less the shortfall of precision
// below the floor; for slam and all also less trajectory_weight_per_m x the trajectory RMSE.
// Thread-safe for concurrent score() calls (the cases are read only).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/io/scan_source.h"
#include "core/sim/truth.h"
#include "core/tune/detection_score.h"
#include "core/tune/mapping_score.h"
#include "core/tune/tune_space.h"

namespace parkmap {

struct TuneScore {
  double objective = 0.0;
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  double trajectory_rmse_m = 0.0;  // slam/all: RMSE over every log's poses; detection: 0
};

class TuneEvaluator {
 public:
  TuneEvaluator(TuneSet set, const TuneObjectiveOptions& objective, int every = 1);

  // Reads a log and its truth into memory (`base` makes the detections reused by every trial
  // of a slam tune: its detector options are the ones the tune keeps). Throws InputError.
  void add_log(ScanSource& source, const Truth& truth, const std::string& truth_name,
               const Params& base);

  // Runs `params` on every log added. `jobs` threads; `stop` as in detection_score.h (the score
  // is then partial: discard it).
  TuneScore score(const Params& params, int jobs, const std::function<bool()>& stop = {}) const;

  TuneSet set() const { return set_; }
  size_t logs() const { return detection_.size() + mapping_.size(); }
  size_t scans() const;

 private:
  TuneSet set_;
  TuneObjectiveOptions objective_;
  int every_;
  std::vector<DetectionCase> detection_;
  std::vector<MappingCase> mapping_;
};

}  // namespace parkmap
