#pragma once
// Hidden end (issue 19, beyond the paper: "a box backed by a wall with no gap for a car's far
// side"). A facade's door recess gives the histogram a car's L: the recess's end wall is the
// near end, the facade beyond it the near side, and the box is placed inside the building. The
// end wall is 0.6 m deep where a car is 1.8 m wide; the scan shows why the rest is not seen: it
// turns at the end wall's far corner onto the recess's back wall, a surface touching that corner
// in front of the box. A parked car whose side is partly hidden is hidden by a separate object
// (another car, a post), with a gap between the two (>= 0.5 m between parked cars); where a
// car's side really ends, the beams beyond it pass on to whatever lies behind.
#include "core/detection/detection.h"
#include "core/detection/structure_options.h"
#include "core/geometry/segment.h"
#include "core/scan/beam_endpoints.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

// Whether an end of `side` (one of the hypothesis' sides; only a side along the box's width, a
// vehicle's end, is tested: a pillar close beside a car's long side is common) is hidden by a
// surface touching it: the box's edge goes on more than hidden_min_m past that end of the seen
// side, and the first return beyond the end beam (skipping up to two beams without a return,
// returns inside `box` and returns within line_tolerance_m of the side's line) lies outside the
// box within hidden_gap_m of the side's end, in front of the box: its beam goes on into the box
// behind it (what lies behind a car's real end, a kerb or a wall, does not count). Sensor frame,
// sensor at the origin; `beams` holds `scan`'s endpoints (BeamEndpoints::of(scan) called). False
// when hidden_gap_m <= 0. Pure.
bool end_hidden_by_structure(const Segment& side, const OrientedBox& box, const LaserScan& scan,
                             const BeamEndpoints& beams, const StructureOptions& options);

// Rejects `h` (accepted) with RejectReason::kHiddenEnd when one of its filtered segments has
// an end hidden by structure (end_hidden_by_structure against h.box).
void reject_hidden_ends(VehicleHypothesis& h, const std::vector<Segment>& segments,
                        const LaserScan& scan, const BeamEndpoints& beams,
                        const StructureOptions& options);

}  // namespace parkmap
