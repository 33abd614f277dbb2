#pragma once
// RunHistory: one small record per scan the pipeline has stepped (time, stage timings, Neff,
// the scan link's score), so the statistics plots can show the whole history up to the scan on
// screen, also after a seek or a catch-up that published only its last frame (headless
// screenshots with --frame N). Written by the worker thread as it steps, read by the UI thread:
// every method is thread-safe.
#include <cstdint>
#include <mutex>
#include <vector>

#include "core/detection/detection_eval.h"
#include "core/pipeline/frame.h"

namespace parkmap::studio {

struct RunSample {
  double t_s = 0.0;  // scan time since the log's first scan
  double detect_ms = 0.0, slam_ms = 0.0, map_ms = 0.0;
  double neff = 0.0;
  int64_t link_scan = -1;   // the scan of the last scan link (-1: none yet)
  double link_score = 0.0;  // its match score
  bool valid = false;       // false: this scan was not stepped since the last reset
  // Against a truth (PipelineRunner::set_truth): this scan's detection scores, as
  // `parkmap eval-detect` counts them (truth_score.h); summed over scans they are its totals.
  bool scored = false;
  StageStats stage1, stage2;
  double path_error_m = -1.0;  // the mean pose's distance to the truth pose (-1: none)
};

// The sample of a pipeline frame; `t0_s`: the log's first scan time.
RunSample run_sample(const Frame& frame, double t0_s);

class RunHistory {
 public:
  // Forgets everything (a new log, new parameters); generation() changes.
  void reset();
  // Sets the sample of scan `index` (stepping again after a seek back overwrites it).
  void set(int64_t index, const RunSample& sample);
  // Copies of the samples of scans [first, last] (fewer when fewer were stepped).
  std::vector<RunSample> samples(int64_t first, int64_t last) const;
  // Counts resets: samples read under another generation belong to another run.
  uint64_t generation() const;

 private:
  mutable std::mutex mutex_;
  std::vector<RunSample> samples_;
  uint64_t generation_ = 0;
};

}  // namespace parkmap::studio
