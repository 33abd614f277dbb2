#include "core/mapping/moved_map.h"

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {

VehicleMap moved_map(VehicleMap map, const Pose2& to) {
  // The covariance over (x, y, theta): x and y turn with the frame, theta only shifts.
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r.topLeftCorner<2, 2>() << std::cos(to.theta), -std::sin(to.theta), std::sin(to.theta),
      std::cos(to.theta);
  for (MapVehicle& v : map.vehicles) {
    v.pose = to * v.pose;
    v.pose.theta = normalize_axis(v.pose.theta);
    v.cov = r * v.cov * r.transpose();
  }
  for (TimedPose& p : map.trajectory) p.pose = to * p.pose;
  return map;
}

}  // namespace parkmap
