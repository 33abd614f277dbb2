#pragma once
// --screenshots DIR: the README set of the real window, written by one headless run:
//   overview.png     the whole window on a busy scan (the default layers, or --layers)
//   gating.png       the scene zoomed on that scan's hypotheses: accepted and rejected gating
//                    boxes with the segments and the scan
//   histogram.png    the pose-histogram heat map of that scan (max over theta, peaks marked)
//   histogram_3d.png the (x, y, theta) volume in the 3D view
//   particles.png    the scene around the robot: particles, trajectories, landmarks
//   scan_match.png   the scene around the robot: the last scan link's submap and matched scan
//   online_map.png   two thirds into the log: the pose graph solved online up to there (map,
//                    grid, the corrected trajectory over the filter's mean path)
//   final_map.png    the last scan: the merged map and the trajectories over the whole log
//   loop_closures.png the last scan: the refinement's loop closures and submap origins over the
//                    refined map
//   statistics.png   the statistics panel at the last scan (counts, timings, Neff plots)
//   parameters.png   the parameter panel
#include <QString>
#include <memory>
#include <vector>

#include "app/studio/studio_options.h"

class QWidget;

namespace parkmap {
class HistogramView;
}

namespace parkmap::studio {

class MainWindow;

// The file names written, in order.
const std::vector<QString>& screenshot_set_names();

// Stages the window for each view of the set in turn, so a test can check every view at known
// pixels before it is saved. Views must be staged in screenshot_set_names() order (later views
// run the log forward). GUI thread only.
class ScreenshotSet {
 public:
  ScreenshotSet(MainWindow& window, StudioOptions options);
  ~ScreenshotSet();

  // Waits for the open log, then picks the scan with the most accepted hypotheses among evenly
  // spaced candidates (or options.frame). False with `error` on failure.
  bool choose_frame(QString* error);
  int frame() const { return best_; }
  // Puts the window in the state of view `name` and returns the widget to grab (the window, a
  // view in it, or a standalone histogram view); null with `error` on failure.
  QWidget* stage(const QString& name, QString* error);

 private:
  bool show(int index, QString* error);

  MainWindow& w_;
  StudioOptions options_;
  int best_ = 0;
  int scans_ = 0;
  std::unique_ptr<HistogramView> standalone_;  // the large heat map for histogram.png
};

// Plays the open log through and writes the set into options.screenshots_dir.
// Exit code (0 ok, 2 bad input, 3 I/O).
int run_screenshot_set(MainWindow& window, const StudioOptions& options);

}  // namespace parkmap::studio
