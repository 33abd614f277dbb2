#pragma once
// One FastSLAM particle: a robot path hypothesis with its own landmark map.
#include "core/geometry/pose2.h"
#include "core/slam/landmark.h"
#include "core/slam/shared_path.h"

namespace parkmap {

struct Particle {
  Pose2 pose;               // robot pose at the latest scan, world frame
  double log_weight = 0.0;  // normalised: the weights of all particles sum to 1
  LandmarkMap landmarks;    // shares nodes with the other particles (copy on write)
  SharedPath path;          // pose at every scan so far (history shared with its ancestors)
};

}  // namespace parkmap
