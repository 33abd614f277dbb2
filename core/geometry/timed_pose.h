#pragma once
#include <vector>

#include "core/geometry/pose2.h"

namespace parkmap {

struct TimedPose {
  double t_s = 0.0;
  Pose2 pose;
};

using Trajectory = std::vector<TimedPose>;

}  // namespace parkmap
