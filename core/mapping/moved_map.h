#pragma once
// A vehicle map moved rigidly into another frame (the studio's live map placed in a reference
// map's frame by the tracking's transform, issue 20).
#include "core/geometry/pose2.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

// Every vehicle's pose becomes `to * pose` (theta kept modulo pi in (-pi/2, pi/2]) and its
// covariance is rotated with it; the trajectory's poses are moved too. Pure function.
VehicleMap moved_map(VehicleMap map, const Pose2& to);

}  // namespace parkmap
