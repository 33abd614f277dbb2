#pragma once
// Vehicle support (paper section 3.3, eq. 1) and the stage-2 decision (validation gating).
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/gating_options.h"
#include "core/detection/vehicle_model_options.h"
#include "core/geometry/angle.h"
#include "core/geometry/segment.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

// Eq. 1, normalised: sum over unordered pairs i < j of |S_i x S_j|, divided by L * l. The paper
// writes the sum over i != j but states that two segments lying exactly on the length and the
// width give L * l, which is the sum over unordered pairs (ordered pairs would give 2 L l); so
// the ideal L-shaped view scores 1. Pure function.
double vehicle_support(const std::vector<Segment>& pieces, const VehicleModelOptions& vehicle);

// Whether the pieces cover one side kind only: no piece within `tolerance_rad` of the vehicle's
// long axis `axis_rad`, or none within it of the normal (pieces between the two are neither
// side). At pi/4 every piece is one or the other, as the paper's two sides. True for no pieces.
bool one_side_only(const std::vector<Segment>& pieces, double axis_rad,
                   double tolerance_rad = 0.25 * kPi);

// Stage 2 on one hypothesis whose `box` and `score` are set: fills the inner and outer boxes
// (3.2), the filtered segments and pieces, the support, the accepted flag and the reason. The
// checks, in order: edge filtering keeps something, it covers both side kinds, support (eq. 1)
// exceeds support_threshold, and (an addition to the paper, free_space.h) no more than
// max_see_through_beams beams of `scan` end in or cross the box scaled by the free-space ratios:
// without it the rotated reading of a car corner (its front taken as a long side, the seen part
// of its long side as the short side, the box reaching over the bay gap and the neighbour) has
// the very same support as the right one.
void gate_hypothesis(VehicleHypothesis& h, const LaserScan& scan,
                     const std::vector<Segment>& segments, const VehicleModelOptions& vehicle,
                     const GatingOptions& options);

}  // namespace parkmap
