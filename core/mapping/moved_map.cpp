#include "core/mapping/moved_map.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {

namespace {

void move_vehicle(MapVehicle& v, const Pose2& to) {
  // The covariance over (x, y, theta): x and y turn with the frame, theta only shifts.
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r.topLeftCorner<2, 2>() << std::cos(to.theta), -std::sin(to.theta), std::sin(to.theta),
      std::cos(to.theta);
  v.pose = to * v.pose;
  v.pose.theta = normalize_axis(v.pose.theta);
  v.cov = r * v.cov * r.transpose();
}

// The pose of `transforms` (non-empty, increasing t_s) nearest in time to t_s.
const Pose2& nearest(const Trajectory& transforms, double t_s) {
  const auto after = std::lower_bound(transforms.begin(), transforms.end(), t_s,
                                      [](const TimedPose& p, double t) { return p.t_s < t; });
  if (after == transforms.begin()) return after->pose;
  if (after == transforms.end()) return transforms.back().pose;
  const auto before = after - 1;
  return t_s - before->t_s <= after->t_s - t_s ? before->pose : after->pose;
}

}  // namespace

VehicleMap moved_map(VehicleMap map, const Pose2& to) {
  for (MapVehicle& v : map.vehicles) move_vehicle(v, to);
  for (TimedPose& p : map.trajectory) p.pose = to * p.pose;
  return map;
}

VehicleMap moved_map_along(VehicleMap map, const Trajectory& transforms) {
  if (transforms.empty()) return map;
  for (MapVehicle& v : map.vehicles)
    move_vehicle(v, nearest(transforms, 0.5 * (v.first_seen_s + v.last_seen_s)));
  for (TimedPose& p : map.trajectory) p.pose = nearest(transforms, p.t_s) * p.pose;
  return map;
}

}  // namespace parkmap
