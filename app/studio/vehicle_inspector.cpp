#include "app/studio/vehicle_inspector.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "core/io/scan_points_export.h"

namespace parkmap::studio {

VehicleInspection inspect_vehicle(const LoadedLog& log, int last, const Trajectory& trajectory,
                                  const MapVehicle& vehicle,
                                  const VehicleInspectorOptions& options) {
  VehicleInspection out;
  out.vehicle = vehicle;
  if (!log.records.empty()) out.t0_s = log.records.front()->scan.t_s;
  const OrientedBox grown{vehicle.pose, vehicle.length_m + 2.0 * options.box_margin_m,
                          vehicle.width_m + 2.0 * options.box_margin_m};
  const Eigen::Vector2d centre = vehicle.pose.translation();
  const double r2 = options.tile.radius_m * options.tile.radius_m;
  std::vector<Eigen::Vector2d> points;
  std::unordered_set<int64_t> cells;
  const int end = std::min(last, log.size() - 1);
  for (int k = 0; k <= end; ++k) {
    const LaserScan& scan = log.records[static_cast<size_t>(k)]->scan;
    const auto robot = pose_at(trajectory, scan.t_s);
    if (!robot) continue;
    ++out.scans_placed;
    const Pose2 sensor = *robot * scan.sensor_in_robot;
    int on_box = 0;
    for (int i = 0; i < scan.size(); ++i) {
      if (!scan.is_valid(i)) continue;
      const Eigen::Vector2d w = sensor.transform(scan.point(i));
      if ((w - centre).squaredNorm() > r2) continue;  // neither on the box nor in the tile
      if (grown.contains(w)) ++on_box;
      const auto ix = static_cast<int64_t>(std::floor(w.x() / options.cell_m));
      const auto iy = static_cast<int64_t>(std::floor(w.y() / options.cell_m));
      if (cells.insert((ix << 32) ^ (iy & 0xffffffff)).second) points.push_back(w);
    }
    if (on_box >= options.min_points) out.scans.push_back({k, scan.t_s, on_box});
  }
  out.tile = render_contact_tile(vehicle, points, options.tile);
  return out;
}

}  // namespace parkmap::studio
