#pragma once
// What the studio shows for one map vehicle (issue 19 item 4): the tile `parkmap inspect
// --contact-sheet` draws for it (core/io/contact_sheet.h), made from the open log's scans placed
// along a trajectory, and the scans whose points fall on its box (the scans that saw it).
// Pure: no Qt; safe on any thread that owns its inputs (the log's records are immutable).
#include <opencv2/core/mat.hpp>
#include <vector>

#include "app/studio/loaded_log.h"
#include "core/geometry/timed_pose.h"
#include "core/io/contact_sheet.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap::studio {

struct VehicleInspectorOptions {
  // A scan saw the vehicle when at least min_points of its beam endpoints lie within the box
  // grown by box_margin_m on every side (a return lies on the box's outline, give or take the
  // pose and range noise).
  double box_margin_m = 0.3;
  int min_points = 3;
  double cell_m = 0.05;  // the tile's points: at most one per cell_m square (as the CLI's)
  ContactSheetOptions tile = [] {
    ContactSheetOptions o;
    o.tile_px = 320;
    return o;
  }();
};

// One scan that saw the vehicle.
struct VehicleScan {
  int index = 0;     // record index in the log
  double t_s = 0.0;  // the scan's time, seconds
  int points = 0;    // its endpoints on the (grown) box
};

struct VehicleInspection {
  MapVehicle vehicle;
  cv::Mat tile;                    // CV_8UC3, BGR: render_contact_tile
  std::vector<VehicleScan> scans;  // in log order
  int scans_placed = 0;            // scans [0, last] with a pose on the trajectory
  double t0_s = 0.0;               // the log's first scan time (the timeline's zero)
};

// Records [0, last] of `log` (clamped to the log), each placed by the robot pose
// pose_at(trajectory, t) (world frame, core/io/scan_points_export.h) times its sensor mounting;
// scans without a pose there are skipped. Throws InputError when options.tile is out of range.
VehicleInspection inspect_vehicle(const LoadedLog& log, int last, const Trajectory& trajectory,
                                  const MapVehicle& vehicle,
                                  const VehicleInspectorOptions& options = {});

}  // namespace parkmap::studio
