#pragma once
// The accumulated context of the structure checks (issue 19): the returns of recent scans from
// other viewpoints, placed by a motion estimate that is precise over a few metres (the
// odometry or the laser odometry: the caller chooses, and clears the context where it breaks). A
// structure seen from several places shows more of itself than one scan does (inside_seen.h). Not
// thread-safe.
#include <deque>
#include <vector>

#include <Eigen/Core>

#include "core/detection/detection.h"
#include "core/detection/structure_options.h"
#include "core/geometry/pose2.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

class StructureContext {
 public:
  explicit StructureContext(const StructureOptions& options) : options_(options) {}

  // Keeps `scan`'s returns (within context_radius_m) when the sensor, at `sensor_pose` (world),
  // moved context_spacing_m or turned 10 degrees since the last kept scan; drops the oldest
  // beyond context_scans.
  void add(const LaserScan& scan, const Pose2& sensor_pose);

  // The kept returns in the frame of a sensor at `sensor_pose` (world), those within
  // context_radius_m of it.
  std::vector<Eigen::Vector2d> points_around(const Pose2& sensor_pose) const;

  // Whether check() would test any of `d`'s hypotheses: some are accepted, scans are kept and
  // one of the accumulated checks is on (structure.max_points_inside, side_continuation_m,
  // attach_min_length_m).
  bool applies_to(const Detection& d) const;
  // The structure checks on the kept returns (reject_by_context, inside_seen.h) for `d`, a scan
  // whose sensor is at `sensor_pose` (world); `outer_ratio`: gating.outer_ratio.
  void check(Detection& d, const Pose2& sensor_pose, double outer_ratio) const;

  bool empty() const { return scans_.empty(); }
  void clear() { scans_.clear(); }

 private:
  StructureOptions options_;
  std::deque<std::vector<Eigen::Vector2d>> scans_;  // world frame
  Pose2 last_kept_;
};

}  // namespace parkmap
