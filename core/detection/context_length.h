#pragma once
// Length from recent scans (issue 19, beyond the paper): a van parked in a row shows one scan
// its near end and a metre or two of its long side, the rest hidden by its neighbour, so the
// refinement (pose_refinement.h) gives it the model's length and places its centre half a car
// behind the seen end: 0.5-1.0 m short of a van's. Driving past, other scans see down the gap
// beside it and show more of that side; the accumulated points measure what one scan cannot.
#include "core/detection/context_points.h"
#include "core/detection/detection.h"
#include "core/detection/gating_options.h"
#include "core/detection/structure_options.h"
#include "core/geometry/oriented_box.h"

namespace parkmap {

// Which end and long side of `box` (sensor frame) face a sensor at the origin: +1 / -1 for the
// box frame's positive / negative half, 0 when the sensor lies within the box's extent along
// that axis (it sees no end, or no long side).
struct Facing {
  int end = 0;   // along the axis (x)
  int side = 0;  // across it (y)
};
Facing facing(const OrientedBox& box);

// `box` made `length_m` long with its end facing the sensor (facing(box).end != 0) in place.
OrientedBox with_length_from_seen_end(const OrientedBox& box, double length_m);

// The length (metres) the points of `context` (recent scans, this scan's sensor frame, sensor
// at the origin) show along `box`'s seen long side from its seen end: points within
// context_line_tolerance_m of the line of the long side facing the sensor, chained from the end
// facing it towards the far one with gaps of at most context_length_gap_m (chain_reach). 0 when
// the sensor faces no end of the box or no long side (nothing anchors the measure), or no point
// is on it. Pure.
double context_side_length_m(const OrientedBox& box, const ContextPoints& context,
                             const StructureOptions& options);

// Lengthens `h` (accepted, its length not measured up to a true end) to its context side length
// plus gating.corner_allowance_m when that is longer than its box, at most
// gating.max_measured_length_m, keeping the seen end in place: a lower bound still, so
// h.length_to_end stays false. Off when context_length_gap_m is 0. Returns whether it changed.
bool lengthen_from_context(VehicleHypothesis& h, const ContextPoints& context,
                           const GatingOptions& gating, const StructureOptions& options);

}  // namespace parkmap
