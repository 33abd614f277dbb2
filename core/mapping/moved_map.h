#pragma once
// A vehicle map moved rigidly into another frame (the studio's live map placed in a reference
// map's frame by the tracking's transform, issue 20).
#include "core/geometry/pose2.h"
#include "core/geometry/timed_pose.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

// Every vehicle's pose becomes `to * pose` (theta kept modulo pi in (-pi/2, pi/2]) and its
// covariance is rotated with it; the trajectory's poses are moved too. Pure function.
VehicleMap moved_map(VehicleMap map, const Pose2& to);

// Each vehicle moved by the transform of its own time: `transforms` (increasing t_s, e.g. a
// tracking's run->saved transform after each step) at the step nearest the middle of the
// vehicle's first and last sighting. A map built along a drifting path placed each vehicle
// with the drift of when it was seen (its estimate averages its sightings), so one transform,
// the latest, would move the early vehicles off. The trajectory is moved pose by pose the same
// way. Empty `transforms`: the map as given. Pure function.
VehicleMap moved_map_along(VehicleMap map, const Trajectory& transforms);

}  // namespace parkmap
