#pragma once
// Fills the statistics panel from the frame on screen.
#include <QElapsedTimer>
#include <cmath>
#include <deque>

#include "app/studio/studio_frame.h"
#include "widgets/stats_view.h"

namespace parkmap::studio {

// Scans per second over the last second of frames shown (counts scans advanced, so playing
// faster than the display rate still reports the pipeline's rate).
class RateMeter {
 public:
  RateMeter() { clock_.start(); }
  void add(int index);
  double scans_per_s() const { return rate_; }

 private:
  QElapsedTimer clock_;
  std::deque<std::pair<double, int>> recent_;  // (wall s, scan index)
  double rate_ = 0.0;
};

// The read-outs and plots for `frame`. The plots show the run's history (frame.history) from
// its first scan up to the frame's scan: after a seek or a re-run they are redrawn from the
// history, while playing they are extended by the scans stepped since the last call.
//
// With a truth (frame.truth) it also shows this scan's scores (of the boxes drawn), the running
// scores of stage 2 from the first scan to this one (summed from the history: what
// `parkmap eval-detect` prints over the same scans and options), the mean trajectory's
// distance to the truth trajectory (now and rms so far) and plots them.
// The distance (m) of the robot pose the pose graph gives at `frame`'s scan (the online solve's
// corrected pose, or the final map's path at the last scan) to the truth's, or -1 without a
// truth pose or a solve shown.
double graph_path_error_m(const StudioFrame& frame);

class FrameStats {
 public:
  void show(StatsView& view, const StudioFrame& frame);
  // The running totals shown (stages 1 and 2; scans scored), up to the last frame shown.
  const StageStats& running_stage1() const { return run1_; }
  const StageStats& running_stage2() const { return run2_; }
  int64_t running_scans() const { return run_scans_; }
  // The rms distance of the mean trajectory to the truth so far (0 without a truth pose).
  double path_rms_m() const {
    return path_count_ ? std::sqrt(path_sq_sum_ / static_cast<double>(path_count_)) : 0.0;
  }

 private:
  void plot_history(StatsView& view, const StudioFrame& frame);
  void show_truth(StatsView& view, const StudioFrame& frame);
  // The scan link's outcome and the loop closures.
  void show_matching(StatsView& view, const Frame& f);

  RateMeter rate_;
  int detect_series_ = -1, slam_series_ = -1, map_series_ = -1, neff_series_ = -1;
  int match_series_ = -1;
  int precision_series_ = -1, recall_series_ = -1, centre_series_ = -1, path_series_ = -1;
  StageStats run1_, run2_;
  int64_t run_scans_ = 0;
  double path_sq_sum_ = 0.0;  // squared trajectory errors summed over the scans with one
  int64_t path_count_ = 0;
  double path_last_m_ = -1.0;
  const RunHistory* plotted_history_ = nullptr;  // identity only
  uint64_t plotted_generation_ = 0;
  int64_t plotted_to_ = -1;    // the last scan plotted
  int64_t plotted_link_ = -1;  // the scan of the last scan link plotted
};

}  // namespace parkmap::studio
