#include "core/grid/grid_builder.h"

#include <algorithm>
#include <cmath>

#include "core/grid/occupancy_grid.h"
#include "core/io/diagnostic.h"
#include "core/io/scan_points_export.h"

namespace parkmap {

namespace {

struct Bounds {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(HUGE_VAL);
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(-HUGE_VAL);
  void add(const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return lo.x() > hi.x(); }
};

// An invalid beam that saw nothing: its range at or beyond the scan's maximum, or infinite. An
// invalid range nearer than that (0, an error code, dazzle) says nothing of the space.
bool no_return(const LaserScan& scan, int i) {
  const float r = scan.ranges_m[static_cast<size_t>(i)];
  return std::isinf(r) || r >= scan.max_range_m;
}

}  // namespace

void clear_vehicles(GridMap& grid, const std::vector<MapVehicle>& vehicles, double margin_m) {
  const double r = grid.resolution_m;
  for (const MapVehicle& v : vehicles) {
    const OrientedBox box{v.pose, v.length_m + 2.0 * margin_m, v.width_m + 2.0 * margin_m};
    Bounds b;
    for (const Eigen::Vector2d& c : box.corners()) b.add(c);
    // Pixels whose centre may lie in the box: columns from x, rows from y (row 0 at the top).
    const int c0 = std::max(0, static_cast<int>(std::floor((b.lo.x() - grid.origin_m.x()) / r)));
    const int c1 =
        std::min(grid.cols() - 1, static_cast<int>(std::ceil((b.hi.x() - grid.origin_m.x()) / r)));
    const int r0 = std::max(
        0, grid.rows() - 1 - static_cast<int>(std::ceil((b.hi.y() - grid.origin_m.y()) / r)));
    const int r1 = std::min(
        grid.rows() - 1,
        grid.rows() - 1 - static_cast<int>(std::floor((b.lo.y() - grid.origin_m.y()) / r)));
    for (int row = r0; row <= r1; ++row) {
      uint8_t* px = grid.image.ptr<uint8_t>(row);
      for (int col = c0; col <= c1; ++col) {
        if (px[col] == GridMap::kOccupied && box.contains(grid.centre(col, row)))
          px[col] = GridMap::kUnknown;
      }
    }
  }
}

std::optional<GridMap> grid_from_steps(const RefinementSteps& steps, const Trajectory& trajectory,
                                       const std::vector<MapVehicle>& vehicles,
                                       const GridOptions& options) {
  const auto placed = [&](const RefinementStep& s) {
    return s.scan_points && s.scan >= 0 && static_cast<size_t>(s.scan) < trajectory.size();
  };
  // First the bounds: every ray (clipped or not) lies in the hull of its sensor and the outline
  // vertices.
  Bounds b;
  for (const auto& s : steps) {
    if (!placed(*s)) continue;
    const Pose2& robot = trajectory[static_cast<size_t>(s->scan)].pose;
    b.add(robot.transform(s->sensor_in_robot.translation()));
    for (const SurfacePolyline& line : s->scan_points->outline) {
      for (const Eigen::Vector2d& v : line) b.add(robot.transform(v));
    }
  }
  if (b.empty()) return std::nullopt;
  OccupancyGrid grid(b.lo, b.hi, options);
  // Each step's surfaces sampled every cell along their simplified outline are its returns.
  const double spacing = options.resolution_m;
  std::vector<Eigen::Vector2d> returns;
  for (const auto& s : steps) {
    if (!placed(*s)) continue;
    const Pose2& robot = trajectory[static_cast<size_t>(s->scan)].pose;
    returns.clear();
    for (const SurfacePolyline& line : s->scan_points->outline) {
      if (line.size() == 1) returns.push_back(robot.transform(line.front()));
      for (size_t i = 0; i + 1 < line.size(); ++i) {
        const Eigen::Vector2d a = robot.transform(line[i]), c = robot.transform(line[i + 1]);
        const int n = std::max(1, static_cast<int>(std::ceil((c - a).norm() / spacing)));
        for (int k = 0; k < n; ++k) returns.push_back(a + (c - a) * (static_cast<double>(k) / n));
        if (i + 2 == line.size()) returns.push_back(c);
      }
    }
    grid.add_scan(robot.transform(s->sensor_in_robot.translation()), returns);
  }
  GridMap out = grid.classify();
  clear_vehicles(out, vehicles, options.vehicle_margin_m);
  return out;
}

GridFromLog grid_from_log(ScanSource& source, const Trajectory& trajectory,
                          const std::vector<MapVehicle>& vehicles, const GridOptions& options) {
  if (trajectory.empty()) throw InputError("occupancy grid: no trajectory to place the scans on");
  // One pass over the log: every ray lies within max range of the trajectory (the mounting
  // offset is below a metre on any robot we read).
  Bounds b;
  for (const TimedPose& p : trajectory) b.add(p.pose.translation());
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(options.max_range_m + 1.0);
  OccupancyGrid grid(b.lo - reach, b.hi + reach, options);
  GridFromLog out;
  std::optional<Pose2> last_cast;
  std::vector<Eigen::Vector2d> world, free_ends;
  while (auto record = source.next()) {
    const LaserScan& scan = record->scan;
    const auto robot = pose_at(trajectory, scan.t_s);
    if (!robot) {
      ++out.scans_outside;
      continue;
    }
    ++out.scans_used;
    if (last_cast) {
      const Pose2 moved = last_cast->between(*robot);
      if (moved.translation().norm() < options.scan_every_m &&
          std::abs(moved.theta) < options.scan_every_rad)
        continue;
    }
    last_cast = *robot;
    ++out.scans_cast;
    const Pose2 sensor = *robot * scan.sensor_in_robot;
    world.clear();
    free_ends.clear();
    const double free_m = std::min(options.no_return_free_m, options.max_range_m);
    for (int i = 0; i < scan.size(); ++i) {
      if (scan.is_valid(i)) {
        world.push_back(sensor.transform(scan.point(i)));
      } else if (free_m > 0.0 && no_return(scan, i)) {
        const double a = scan.angle(i);
        free_ends.push_back(sensor.transform(free_m * Eigen::Vector2d(std::cos(a), std::sin(a))));
      }
    }
    grid.add_scan(sensor.translation(), world, free_ends);
  }
  out.grid = grid.classify();
  clear_vehicles(out.grid, vehicles, options.vehicle_margin_m);
  return out;
}

}  // namespace parkmap
