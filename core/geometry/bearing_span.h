#pragma once
// The bearings under which a box is seen from the origin of its frame (the sensor): used by the
// free-space test of detection (beams through a hypothesis, section 3.3) and by FastSLAM's
// negative evidence (the beams across a landmark).
#include "core/geometry/oriented_box.h"

namespace parkmap {

struct BearingSpan {
  double centre_rad = 0.0;  // bearing of the box's centre, atan2 in (-pi, pi]
  double lo_rad = 0.0;      // offsets of the extreme corners' bearings from it: lo <= 0 <= hi
  double hi_rad = 0.0;
};

// For a box that does not contain the origin (so its corners span less than pi around the
// centre's bearing and never wrap). Equal, bit for bit, to the min / max over all four corners'
// angle_diff(atan2(corner), centre), with two atan2 instead of four. Pure function.
BearingSpan bearing_span(const OrientedBox& box);

}  // namespace parkmap
