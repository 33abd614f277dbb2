#pragma once
// Pose refinement of a gated hypothesis from its filtered segments (an addition to the paper,
// which takes the histogram cell as the vehicle pose). The histogram places the centre half the
// model length L behind the seen short side and half the model width behind the seen long side;
// real vehicles are 3.8-5.2 m long, so the centre of a short car seen end-on is 0.35 m off. Where
// the scan shows where a side ends, the refinement measures the size instead.
#include <utility>
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/gating_options.h"
#include "core/detection/vehicle_model_options.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

// Returns the refined box of `h` (whose box and filtered pieces/segments are set):
//  - axis: the length-weighted mean direction of the pieces within axis_tolerance_deg of the
//    axis or its normal (short-side pieces turned by 90 deg);
//  - along the axis, from the seen short side: the extent of the long-side pieces when the long
//    side's far end is a true end (the first valid beam beyond it, within 2 beams, returns from at
//    least end_jump_m farther and off the segment's line by more than end_line_tolerance_m: a
//    side seen at grazing incidence continues on its line), plus end_gap_fraction of the unseen
//    gap up to where the next beam crosses the side's line (at most 1 m; length only) and
//    corner_allowance_m
//    for the rounded corner, clamped to [inner_ratio x L, max(outer_ratio x L,
//    max_measured_length_m)] (a real fleet's vans, issue 19); else the model length (or the
//    extent when longer) clamped to [inner_ratio, outer_ratio] x L (the sizes the gating boxes
//    allow: a side whose end is not seen, e.g. a wall going on, is never longer); the same
//    across the axis from the seen long side (max_measured_width_m, no gap);
//  - a width measured up to true ends of at least van_min_width_m with a length not measured so
//    takes van_length_m as the model length (the extent when longer, at most
//    max(outer_ratio x L, max_measured_length_m));
//  - a dimension with no side seen on either end keeps the histogram's centre.
// The box's size is the estimated one. All in the scan's sensor frame. Pure function.
// `to_end` (optional) receives whether the length (first) and the width (second) were measured
// up to a true far end.
OrientedBox refine_vehicle_pose(const VehicleHypothesis& h, const std::vector<Segment>& segments,
                                const LaserScan& scan, const VehicleModelOptions& vehicle,
                                const GatingOptions& options,
                                std::pair<bool, bool>* to_end = nullptr);

}  // namespace parkmap
