#pragma once
// The final map: vehicle poses in the world frame (origin = pose of the first scan).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/timed_pose.h"
#include "core/mapping/vehicle_size_estimate.h"
#include "core/pipeline/params.h"

namespace parkmap {

struct MapVehicle {
  int id = 0;
  Pose2 pose;  // centre and long axis; theta in (-pi/2, pi/2]
  // Its size (vehicle_size_estimate.h): measured where the detector saw both ends (long sides),
  // else the model's; the std of that estimate; its class from the measured length.
  double length_m = 4.5;
  double width_m = 1.8;
  double length_std_m = 0.0;
  double width_std_m = 0.0;
  bool length_measured = false;
  bool width_measured = false;
  SizeClass size_class = SizeClass::kUnknown;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  // over (x, y, theta)
  double support = 0.0;                           // best vehicle support seen (eq. 1, normalised)
  int observations = 0;
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;

  OrientedBox box() const { return {pose, length_m, width_m}; }
};

// A tree trunk of the map (point landmarks, issue 10): its centre in the world frame.
struct MapTree {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double diameter_m = 0.0;                        // largest fitted diameter seen
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();  // over (x, y)
  int observations = 0;
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;
};

struct VehicleMap {
  std::vector<MapVehicle> vehicles;
  std::vector<MapTree> trees;  // with pipeline.landmarks = trees (then `vehicles` is empty)
  Params params;               // the full params used to build it
  std::string source_log;      // name of the log
  int64_t source_scans = 0;
  Trajectory trajectory;  // weighted-mean robot trajectory (not part of map.json)
};

}  // namespace parkmap
