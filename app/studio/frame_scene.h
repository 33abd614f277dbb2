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
  void reset() {
    history_.clear();
    has_extent_ = false;
    shown_map_ = nullptr;
    shown_link_ = nullptr;
    shown_loops_ = nullptr;
    shown_grid_ = nullptr;
  }
  // The world rectangle covering everything shown since the last reset (scans, robot, map);
  // false when nothing was shown.
  bool extent(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const;
  ScanHistory& history() { return history_; }

 private:
  void show_slam(SceneView& view, const StudioFrame& frame);
  // The log's GPS fixes aligned to the mean trajectory so far (issue 10).
  void show_gps(SceneView& view, const StudioFrame& frame);
  void grow_extent(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi);

  ScanHistory history_;
  bool has_extent_ = false;
  const void* shown_map_ = nullptr;    // the map drawn (identity only, never dereferenced)
  const void* shown_link_ = nullptr;   // ... the scan link
  const void* shown_loops_ = nullptr;  // ... the loop closures
  const void* shown_grid_ = nullptr;   // ... the occupancy grid
  Eigen::Vector2d extent_lo_{0.0, 0.0}, extent_hi_{0.0, 0.0};
};

// The world-frame bounding box of the frame's scan points and robot (for framing the view).
void scan_bounds(const StudioFrame& frame, Eigen::Vector2d& lo, Eigen::Vector2d& hi);

}  // namespace parkmap::studio
