#pragma once
// What the studio shows of one update step's scan link (scan_links.h; issue 17): the match's
// outcome and, for drawing, the matched scan and the submap it was matched against, both in the
// world frame. Built once per update step and shared (immutable) by the frames after it.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/scanmatch/local_submap.h"
#include "core/scanmatch/scan_match_result.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

struct ScanLinkView {
  // At most this many submap points are kept (evenly thinned): enough to see the structure.
  static constexpr size_t kMaxSubmapPoints = 1500;

  int64_t scan = -1;      // the update step's scan index in the log
  ScanMatchResult match;  // poses in the linker's own (submap) frame, not the world frame
  bool linked = false;    // the match became a pose-graph factor (scan_links.h)
  Pose2 robot_world;      // the filter's robot pose at that scan (world frame)
  // The scan's matched points (ScanPoints::matched) at the filter's pose, and the submap's
  // returns moved by the same rigid motion that takes the match's pose to the filter's: the
  // overlay shows the match as the matcher saw it, placed where the robot is drawn.
  std::vector<Eigen::Vector2d> scan_world;
  std::vector<Eigen::Vector2d> submap_world;

  // The match was refused (low score, too few points): the step fell back to the odometry.
  // Not a rejection: the first scan of a submap (nothing to match) and a degenerate match,
  // which is used along its constrained directions.
  bool rejected() const {
    return match.status == ScanMatchStatus::kLowScore ||
           match.status == ScanMatchStatus::kTooFewPoints;
  }
};

// The view of a match of `points` (robot frame) against `submap`, the robot being at
// `world_pose` (world frame). `inserted`: the scan is already the submap's newest (left out:
// the view shows what the scan was matched against).
std::shared_ptr<const ScanLinkView> make_scan_link_view(int64_t scan, const ScanMatchResult& match,
                                                        bool linked, const ScanPoints& points,
                                                        const LocalSubmap& submap, bool inserted,
                                                        const Pose2& world_pose);

}  // namespace parkmap
