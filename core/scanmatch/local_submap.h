#pragma once
// The local map that scans are matched against: the last scans, inserted at their matched poses,
// as two overlapping distance grids (Hess et al. 2016, sec. IV: Cartographer's pair of active
// submaps). Every scan goes into both; matching uses the older, fuller one; when that one holds
// submap_scans scans it is dropped and a new one is started. So the matching grid always holds
// between submap_scans / 2 and submap_scans of the latest scans (fewer only at the start), its
// size stays bounded as the robot travels, and no scan has to be removed from a grid.
// Not thread-safe for writes; const methods may be called concurrently.
#include <cstdint>
#include <deque>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/scanmatch/distance_grid.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

class LocalSubmap {
 public:
  explicit LocalSubmap(const ScanMatchOptions& options);

  // Adds a scan's points (robot frame, from extract_scan_points) taken at `pose`, the robot's
  // pose in the world frame. A scan without returns counts as a scan but adds nothing.
  void insert(const ScanPoints& scan, const Pose2& pose);
  // Makes the matching grid hold [lo, hi] (world frame) at once (DistanceGrid::reserve): for a
  // submap built from scans known in advance.
  void reserve(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    grids_[older_].reserve(lo, hi);
  }
  void clear();

  // True while the matching grid holds no segment (nothing to match against).
  bool empty() const { return grid().empty(); }
  // The grid scans are matched against (for drawing: distance_m / segments()).
  const DistanceGrid& grid() const { return grids_[older_]; }
  // Scans inserted into grid(), and their poses and returns (world frame), oldest first.
  int scan_count() const { return counts_[older_]; }
  const std::deque<Pose2>& poses() const { return poses_; }
  // World-frame returns of the scans in grid() but the newest `skip_newest`, for drawing: every
  // one, or with `max_points` every k-th (k = n / max_points + 1, oldest first) of their n.
  std::vector<Eigen::Vector2d> points(size_t skip_newest = 0, size_t max_points = SIZE_MAX) const;

 private:
  ScanMatchOptions options_;
  DistanceGrid grids_[2];
  int counts_[2] = {0, 0};
  int older_ = 0;
  std::deque<Pose2> poses_;                           // of the scans in grid()
  std::deque<std::vector<Eigen::Vector2d>> returns_;  // ... in the world frame
};

}  // namespace parkmap
