#pragma once
// The accumulated context of the structure checks (issue 19): the returns of recent scans from
// other viewpoints, placed by a motion estimate that is precise over a few metres (the
// odometry or the laser odometry: the caller chooses, and clears the context where it breaks). A
// structure seen from several places shows more of itself than one scan does (inside_seen.h). Not
// thread-safe.
#include <deque>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/detection/detection.h"
#include "core/detection/gating_options.h"
#include "core/detection/recent_sizes.h"
#include "core/detection/structure_options.h"
#include "core/geometry/pose2.h"
#include "core/scan/laser_scan.h"
#include "core/scanmatch/laser_odometry.h"
#include "core/scanmatch/scan_match_options.h"

namespace parkmap {

class StructureContext {
 public:
  // `scanmatch`: the laser odometry that places the kept scans (structure.context_scan_match).
  explicit StructureContext(const StructureOptions& options,
                            const ScanMatchOptions& scanmatch = ScanMatchOptions{});

  // Where the recent scans have the robot now (world): `motion_pose`, the odometry's (or the
  // laser odometry's) robot pose in any fixed frame, continuous since the last clear(), moved
  // from the last kept scan's matched pose (structure.context_scan_match: each kept scan is
  // matched against the kept ones before it; off: `motion_pose` itself). Over the context's
  // 9 m a wheel odometry's heading drift puts cars' own far sides into their boxes (surface-lot
  // seed 3, per-scan recall with the recent scans 0.743 placed by the odometry, 0.909 matched).
  Pose2 placed(const Pose2& motion_pose) const;

  // Keeps `scan`'s returns (within context_radius_m) when the robot, at placed(motion_pose),
  // moved context_spacing_m or turned 10 degrees since the last kept scan, at its matched pose;
  // drops the oldest beyond context_scans. `motion_matched`: `motion_pose` is a laser odometry's
  // already (every scan matched, no wheel odometry): the kept scan is not matched again.
  void add(const LaserScan& scan, const Pose2& motion_pose, bool motion_matched = false);

  // The kept returns in the frame of a sensor at `sensor_pose` (world), those within
  // context_radius_m of it.
  std::vector<Eigen::Vector2d> points_around(const Pose2& sensor_pose) const;

  // Whether check() would test any of `d`'s hypotheses: some are accepted, scans are kept and
  // one of the accumulated checks is on (structure.max_points_inside, side_continuation_m,
  // attach_min_length_m, context_length_gap_m, recent_size_end_m).
  bool applies_to(const Detection& d) const;
  // The structure checks on the kept returns (reject_by_context, inside_seen.h) for `d`, a scan
  // whose sensor is at `sensor_pose` (world); then the lengths of the accepted hypotheses whose
  // far end this scan did not show: the recent scans' measured one (recent_sizes.h), or else a
  // lower bound from the kept returns along the seen side (context_length.h). `gating`: the
  // outer ratio, corner allowance and largest measured length.
  void check(Detection& d, const Pose2& sensor_pose, const GatingOptions& gating) const;
  // Remembers the sizes `d` (checked, the same scan and pose) measured up to a true end
  // (RecentSizes::add; min_length_m: gating.inner_ratio x vehicle.length_m).
  void remember(const Detection& d, const Pose2& sensor_pose, double min_length_m) {
    sizes_.add(d, sensor_pose, min_length_m);
  }

  bool empty() const { return scans_.empty(); }
  void clear();

 private:
  StructureOptions options_;
  std::deque<std::vector<Eigen::Vector2d>> scans_;  // world frame
  RecentSizes sizes_;
  std::optional<LaserOdometry> laser_;  // context_scan_match: its submap of the kept scans
  Pose2 last_kept_;                     // robot pose of the last kept scan (world, matched)
  Pose2 last_motion_;                   // motion_pose at the last kept scan
};

}  // namespace parkmap
