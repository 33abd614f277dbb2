#pragma once
// --screenshots DIR: the README set of the real window, written by one headless run:
//   overview.png    the whole window on a busy scan (all layers)
//   gating.png      the scene zoomed on that scan's hypotheses: accepted and rejected gating
//                   boxes with the segments and the scan
//   histogram.png   the pose-histogram heat map of that scan (max over theta, peaks marked)
//   histogram_3d.png the (x, y, theta) volume in the 3D view
//   particles.png   the scene around the robot: particles, trajectories, landmarks
//   final_map.png   the last scan: the merged map and the trajectories over the whole log
#include <QString>
#include <vector>

#include "app/studio/studio_options.h"

namespace parkmap::studio {

class MainWindow;

// The file names written, in order.
const std::vector<QString>& screenshot_set_names();

// Plays the open log through, picks the scan with the most accepted hypotheses among evenly
// spaced candidates (or options.frame), and writes the set into options.screenshots_dir.
// Exit code (0 ok, 2 bad input, 3 I/O).
int run_screenshot_set(MainWindow& window, const StudioOptions& options);

}  // namespace parkmap::studio
