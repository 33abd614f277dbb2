#pragma once
// Free-space check of a vehicle hypothesis (an addition to the paper's gating, see
// vehicle_support.h): the laser cannot see into a vehicle, so no beam may end inside it or pass
// through it. Counted on a box shrunk from the hypothesis so that vehicles longer or shorter
// than the model, and hypotheses off by a few decimetres, still pass.
#include "core/geometry/oriented_box.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

struct BeamsThroughBox {
  int valid = 0;      // valid beams whose ray from the sensor to the endpoint enters the box
  int no_return = 0;  // invalid beams (no echo) within the box's bearings, except those within
                      // 2 beams of a beam ending in front of the box (a dropout on dark paint
                      // looks like no echo): they would have crossed it
};

// Counts the beams of `scan` against `box` (sensor frame, sensor at the origin). Only beams
// whose bearing lies within the box's angular extent are tested. When the sensor lies inside the
// box every valid beam counts. Assumes the scan's field of view is below 2 pi.
BeamsThroughBox beams_through_box(const LaserScan& scan, const OrientedBox& box);

}  // namespace parkmap
