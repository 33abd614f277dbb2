#pragma once
// Fills the statistics panel from the frame on screen.
#include <QElapsedTimer>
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
class FrameStats {
 public:
  void show(StatsView& view, const StudioFrame& frame);

 private:
  void plot_history(StatsView& view, const StudioFrame& frame);
  // The scan link's outcome and the loop closures.
  void show_matching(StatsView& view, const Frame& f);

  RateMeter rate_;
  int detect_series_ = -1, slam_series_ = -1, map_series_ = -1, neff_series_ = -1;
  int match_series_ = -1;
  const RunHistory* plotted_history_ = nullptr;  // identity only
  uint64_t plotted_generation_ = 0;
  int64_t plotted_to_ = -1;    // the last scan plotted
  int64_t plotted_link_ = -1;  // the scan of the last scan link plotted
};

}  // namespace parkmap::studio
