#pragma once
// Statistics of a pipeline run for stats.json (issue 4): scans, scans per second, per-stage
// time per scan (mean, median, p95), Neff statistics, landmark counts.
#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/pipeline/frame.h"

namespace parkmap {

struct Quantiles {
  double mean = 0.0, median = 0.0, p95 = 0.0, max = 0.0;
};
// Of `values` (copied and sorted); zeros when empty.
Quantiles quantiles(std::vector<double> values);

class RunStats {
 public:
  // Adds one frame's figures (O(1) amortised; keeps one number per stage per scan).
  void add(const Frame& frame);

  int64_t scans() const { return static_cast<int64_t>(total_ms_.size()); }
  // {"scans", "wall_s", "scans_per_second", "stage_ms": {"detect", "slam", "map", "total"},
  //  "neff": {...}, "resamples", "landmarks": {...}, "map_vehicles", "observations": {...},
  //  "scan_matching": {"matches", "used", "degenerate", "rejected": {"total", by reason},
  //  "mean_score", "ms": {"mean", "median", "p95"}}} (slam.motion; zeros when none ran).
  // `wall_s` is the run's wall-clock time; `map_vehicles` the final map's size.
  nlohmann::json to_json(double wall_s, int64_t map_vehicles) const;

 private:
  nlohmann::json scan_matching_json() const;

  std::vector<double> detect_ms_, slam_ms_, map_ms_, total_ms_, neff_;
  int64_t resamples_ = 0, map_runs_ = 0;
  int64_t accepted_ = 0, rejected_ = 0, rescued_ = 0, created_ = 0, removed_ = 0;
  int64_t associated_ = 0;
  size_t landmarks_last_ = 0, landmarks_max_ = 0;
  int particles_ = 0;
  // Scan matching: matches by status (ScanMatchStatus order), used, their scores and times.
  std::array<int64_t, 5> match_status_{};
  int64_t matches_used_ = 0;
  double score_sum_ = 0.0;
  std::vector<double> match_ms_;
};

}  // namespace parkmap
