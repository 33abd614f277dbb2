#pragma once
// The occupancy grid of a run's static structure (core/grid/occupancy_grid.h) from its scans
// placed along the final trajectory, with the map's vehicles taken out (clear_vehicles).
// Two sources of scans: the log read again (`parkmap run LOG`, `parkmap export --log`): every
// scan's returns; and the refinement's steps (`parkmap run --port`, a live session has no log):
// the surfaces of each update step's scan as scan matching keeps them for loop closure.
#include <optional>
#include <vector>

#include "core/geometry/timed_pose.h"
#include "core/grid/grid_map.h"
#include "core/grid/grid_options.h"
#include "core/io/scan_source.h"
#include "core/mapping/refinement_step.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

// Occupied cells inside a vehicle's box grown by margin_m on every side become unknown.
void clear_vehicles(GridMap& grid, const std::vector<MapVehicle>& vehicles, double margin_m);

// From each step that kept its scan points (RefinementStep::scan_points, kept with loop.enabled
// and mapping.refine_scan_links) at the robot pose trajectory[step.scan] (the final trajectory,
// one pose per scan): the returns are its outline's surfaces (returns between
// scanmatch.min_range_m and max_range_m, linked into surfaces, simplified within
// scanmatch.line_tolerance_m) sampled every cell; its own returns are not kept. nullopt when no
// step kept its points.
std::optional<GridMap> grid_from_steps(const RefinementSteps& steps, const Trajectory& trajectory,
                                       const std::vector<MapVehicle>& vehicles,
                                       const GridOptions& options);

struct GridFromLog {
  GridMap grid;
  int64_t scans_used = 0;     // scans with a trajectory pose at their time
  int64_t scans_cast = 0;     // ... of them cast (options.scan_every_m, scan_every_rad)
  int64_t scans_outside = 0;  // scans with no trajectory pose at their time (skipped)
};

// The records of `source` with a pose on `trajectory` at their time (pose_at,
// core/io/scan_points_export.h), one whenever the robot moved options.scan_every_m or turned
// options.scan_every_rad since the last one cast, their valid beams' returns through robot pose
// * scan.sensor_in_robot; beams without a return (range at or beyond scan.max_range_m) are free
// up to options.no_return_free_m. Throws what the source throws, InputError when `trajectory`
// is empty.
GridFromLog grid_from_log(ScanSource& source, const Trajectory& trajectory,
                          const std::vector<MapVehicle>& vehicles, const GridOptions& options);

}  // namespace parkmap
