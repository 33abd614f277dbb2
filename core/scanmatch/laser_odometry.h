#pragma once
// Laser odometry: each scan matched against a local submap of the previous ones and inserted at
// its matched pose. The stateful piece a pipeline holds; matching and the submap are also usable
// alone (scan_matcher.h, local_submap.h). Not thread-safe.
#include <functional>

#include "core/scan/laser_scan.h"
#include "core/scanmatch/local_submap.h"
#include "core/scanmatch/scan_match_result.h"
#include "core/scanmatch/scan_matcher.h"

namespace parkmap {

class LaserOdometry {
 public:
  explicit LaserOdometry(const ScanMatchOptions& options);

  // Matches `scan` from `predicted_pose` (robot pose, world frame: e.g. the last matched pose
  // composed with the wheel-odometry motion, or the last pose itself without odometry) and
  // updates the submap:
  // - accepted: inserted at the matched pose;
  // - degenerate: inserted at the matched pose too (its free direction stays at the guess, held
  //   by the refinement's prior), so a corridor keeps being mapped;
  // - empty submap (the first scan): inserted at the predicted pose;
  // - low score: not inserted; after max_consecutive_rejections of them in a row the submap is
  //   restarted from this scan at the predicted pose (the robot has left it);
  // - too few points: nothing changes.
  // result.pose is the pose to use in every case (the predicted one when nothing was matched).
  ScanMatchResult add_scan(const LaserScan& scan, const Pose2& predicted_pose);
  // The same from the scan's points (extract_scan_points with options()).
  ScanMatchResult add_points(const ScanPoints& points, const Pose2& predicted_pose);
  // The same, but after an accepted or degenerate match place(result) may move result.pose
  // (the pose the scan goes into the submap at) and returns whether the scan goes in at all:
  // for a caller that filters the matched pose (core/scanmatch/velocity_filter.h), so that the
  // submap is built where the path is, and inserts only every so far.
  ScanMatchResult add_points(const ScanPoints& points, const Pose2& predicted_pose,
                             const std::function<bool(ScanMatchResult&)>& place);

  void reset();
  const LocalSubmap& submap() const { return submap_; }
  const ScanMatcher& matcher() const { return matcher_; }
  int consecutive_rejections() const { return rejections_; }

 private:
  ScanMatcher matcher_;
  LocalSubmap submap_;
  int rejections_ = 0;
};

}  // namespace parkmap
