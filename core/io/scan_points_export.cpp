#include "core/io/scan_points_export.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/cell_thinning.h"

namespace parkmap {

std::optional<Pose2> pose_at(const Trajectory& trajectory, double t_s, double tolerance_s) {
  if (trajectory.empty()) return std::nullopt;
  if (t_s < trajectory.front().t_s - tolerance_s || t_s > trajectory.back().t_s + tolerance_s) {
    return std::nullopt;
  }
  const auto after = std::lower_bound(trajectory.begin(), trajectory.end(), t_s,
                                      [](const TimedPose& p, double t) { return p.t_s < t; });
  if (after == trajectory.begin()) return trajectory.front().pose;
  if (after == trajectory.end()) return trajectory.back().pose;
  const TimedPose& a = *(after - 1);
  const TimedPose& b = *after;
  const double span = b.t_s - a.t_s;
  const double u = span > 0.0 ? (t_s - a.t_s) / span : 0.0;
  return Pose2(a.pose.x + u * (b.pose.x - a.pose.x), a.pose.y + u * (b.pose.y - a.pose.y),
               a.pose.theta + u * angle_diff(b.pose.theta, a.pose.theta));
}

WorldScanPoints world_scan_points(ScanSource& source, const Trajectory& trajectory, double cell_m,
                                  const std::function<void(int64_t)>& progress) {
  WorldScanPoints out;
  CellThinning cells(cell_m);
  int64_t index = 0;
  for (; auto record = source.next(); ++index) {
    if (progress) progress(index + 1);
    const LaserScan& scan = record->scan;
    const auto robot = pose_at(trajectory, scan.t_s);
    if (!robot) {
      if (out.scans_outside++ == 0) {
        out.first_outside_index = index;
        out.first_outside_t_s = scan.t_s;
      }
      continue;
    }
    ++out.scans_used;
    const Pose2 sensor = *robot * scan.sensor_in_robot;
    for (int i = 0; i < scan.size(); ++i) {
      if (!scan.is_valid(i)) continue;
      const Eigen::Vector2d w = sensor.transform(scan.point(i));
      if (cells.insert(w)) out.points.push_back(w);
    }
  }
  return out;
}

}  // namespace parkmap
