#pragma once
// The scan endpoints of a log placed in the world frame along the map's trajectory, drawn under
// the vehicles by the SVG and PNG exports (`parkmap export --scan-points LOG`).
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "core/geometry/timed_pose.h"
#include "core/io/scan_source.h"

namespace parkmap {

struct WorldScanPoints {
  std::vector<Eigen::Vector2d> points;  // world frame, at most one per cell, in reading order
  int64_t scans_used = 0;
  int64_t scans_outside = 0;         // scans with no trajectory pose at their time (skipped)
  int64_t first_outside_index = -1;  // 0-based record index of the first of them, -1: none
  double first_outside_t_s = 0.0;    // its time, seconds (when first_outside_index >= 0)
};

// The robot pose at time t_s, linearly interpolated between the trajectory's neighbouring poses
// (heading along the shorter arc). nullopt when t_s lies more than tolerance_s outside the
// trajectory's time span or the trajectory is empty. `trajectory` must be sorted by time.
std::optional<Pose2> pose_at(const Trajectory& trajectory, double t_s, double tolerance_s = 0.5);

// Reads every record of `source`; each valid beam endpoint goes to the world frame through
// robot pose (pose_at the scan's time) * scan.sensor_in_robot (the world frame of the map,
// DESIGN.md). Points are thinned to one per cell_m square so a long log stays drawable.
// `progress`, when set, is called after each record with the number of records read so far.
// Throws what the source throws (InputError, IoError).
WorldScanPoints world_scan_points(ScanSource& source, const Trajectory& trajectory,
                                  double cell_m = 0.05,
                                  const std::function<void(int64_t)>& progress = {});

}  // namespace parkmap
