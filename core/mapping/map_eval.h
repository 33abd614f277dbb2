#pragma once
// Accuracy of a map and a trajectory against ground truth (issue 4, `parkmap eval`):
//   - a map vehicle matches a truth vehicle when its centre is within centre_tolerance_m and
//     its axis within axis_tolerance_rad modulo pi; matching is one-to-one, nearest first;
//   - precision = matched map vehicles / map vehicles; recall = matched / truth vehicles
//     considered (e.g. those seen from two sides in at least two scans);
//   - centre RMSE and axis RMSE over the matched pairs;
//   - trajectory: absolute position error (RMSE and max) of each estimated pose against the
//     truth pose at its time (linear interpolation), both in the world frame of the first
//     scan, so no alignment is applied.
#include <utility>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/oriented_box.h"
#include "core/geometry/timed_pose.h"
#include "core/mapping/vehicle_map.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

struct MapEvalOptions {
  double centre_tolerance_m = 0.5;
  double axis_tolerance_rad = deg2rad(10.0);
  int min_seen_scans = 2;  // a truth vehicle counts for recall when seen in this many scans
};

struct MapEval {
  int map_vehicles = 0;
  int truth_vehicles = 0;
  int truth_considered = 0;  // counted for recall
  int matched = 0;           // matched pairs (any truth vehicle)
  int matched_considered = 0;
  double centre_rmse_m = 0.0;
  double axis_rmse_rad = 0.0;
  std::vector<std::pair<int, int>> pairs;  // the matches: (map index, truth index)
  double precision() const { return map_vehicles ? double(matched) / map_vehicles : 1.0; }
  double recall() const {
    return truth_considered ? double(matched_considered) / truth_considered : 1.0;
  }
};

// `considered[i]` says whether truth vehicle i counts for recall (empty: all count).
MapEval evaluate_map(const std::vector<MapVehicle>& map, const std::vector<OrientedBox>& truth,
                     const std::vector<bool>& considered = {}, const MapEvalOptions& options = {});

struct TrajectoryEval {
  int poses = 0;  // estimated poses inside the truth's time span
  double rmse_m = 0.0;
  double max_m = 0.0;
  double heading_rmse_rad = 0.0;
};

TrajectoryEval evaluate_trajectory(const Trajectory& estimate, const Trajectory& truth);

// Adds 1 to seen_scans[i] for every truth vehicle (world frame) that `scan`, taken with the
// robot at `robot_pose` (world), sees from two sides (detection_eval.h's definition).
void count_seen(const LaserScan& scan, const Pose2& robot_pose,
                const std::vector<OrientedBox>& truth, std::vector<int>& seen_scans);

}  // namespace parkmap
