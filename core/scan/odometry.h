#pragma once
// Odometry: the robot's dead-reckoned pose in its own odometry frame at a time.
#include "core/geometry/pose2.h"

namespace parkmap {

struct Odometry {
  double t_s = 0.0;
  Pose2 pose;  // cumulative pose in the odometry frame (metres, radians)

  // Motion from `prev` to this reading, expressed in prev's robot frame.
  Pose2 delta_from(const Odometry& prev) const { return prev.pose.between(pose); }
};

}  // namespace parkmap
