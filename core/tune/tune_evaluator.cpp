#include "core/tune/tune_evaluator.h"

#include <cmath>

namespace parkmap {

TuneEvaluator::TuneEvaluator(TuneSet set, const TuneObjectiveOptions& objective, int every)
    : set_(set), objective_(objective), every_(every < 1 ? 1 : every) {}

void TuneEvaluator::add_log(ScanSource& source, const Truth& truth, const std::string& truth_name,
                            const Params& base) {
  if (set_ == TuneSet::kDetection) {
    detection_.push_back(make_detection_case(source, truth, truth_name, every_));
    return;
  }
  mapping_.push_back(make_mapping_case(source, truth));
  // A slam tune leaves the detector's options as they are: detect once, not in every trial.
  if (set_ == TuneSet::kSlam) precompute_detections(mapping_.back(), base);
}

size_t TuneEvaluator::scans() const {
  size_t n = 0;
  for (const auto& c : detection_) n += c.scans.size();
  for (const auto& c : mapping_) n += c.records.size();
  return n;
}

TuneScore TuneEvaluator::score(const Params& params, int jobs,
                               const std::function<bool()>& stop) const {
  TuneScore s;
  if (set_ == TuneSet::kDetection) {
    const DetectionEval e = score_detection(detection_, params, jobs, stop);
    s.precision = e.stage2.precision();
    s.recall = e.stage2.recall();
  } else {
    const std::vector<MappingScore> m = score_mapping(mapping_, params, jobs, stop);
    s.precision = pooled_precision(m);
    s.recall = pooled_recall(m);
    double sum_sq = 0.0;
    long poses = 0;
    for (const MappingScore& x : m) {
      sum_sq += x.trajectory.rmse_m * x.trajectory.rmse_m * x.trajectory.poses;
      poses += x.trajectory.poses;
    }
    s.trajectory_rmse_m = poses ? std::sqrt(sum_sq / double(poses)) : 0.0;
  }
  s.f1 = f1_score(s.precision, s.recall);
  s.objective = tune_objective(s.precision, s.recall, objective_) -
                objective_.trajectory_weight_per_m * s.trajectory_rmse_m;
  return s;
}

}  // namespace parkmap
