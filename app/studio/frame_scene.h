#pragma once
// Turns the StudioFrame the UI is about to show into the scene view's layer data.
#include "app/studio/studio_frame.h"
#include "widgets/scene/scan_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {

class FrameScene {
 public:
  // Rebuilds every layer of `view` for `frame` (and adds its scan to the history).
  void show(SceneView& view, const StudioFrame& frame);
  // Forgets accumulated state (a new log).
  void reset() { history_.clear(); }
  ScanHistory& history() { return history_; }

 private:
  ScanHistory history_;
};

// The world-frame bounding box of the frame's scan points and robot (for framing the view).
void scan_bounds(const StudioFrame& frame, Eigen::Vector2d& lo, Eigen::Vector2d& hi);

}  // namespace parkmap::studio
