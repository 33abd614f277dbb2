#pragma once
// Attached structure (issue 19, beyond the paper): a porch, an annex or a bay of a facade has a
// car's size and a car's L, but it is built onto the wall: the scan runs from its side straight
// onto a long surface, with no gap. A parked car stands free: beyond its corners the beams pass
// into the gap around it before they reach anything else.
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/structure_options.h"

namespace parkmap {

// The length (m) of the longest segment of `segments` that is not one of `h`'s filtered segments
// and continues one of them without a gap: its end within attach_gap_m of theirs, its end beam
// within 2 beams. 0 when there is none. Sensor frame. Pure.
double attached_length_m(const VehicleHypothesis& h, const std::vector<Segment>& segments,
                         const StructureOptions& options);

}  // namespace parkmap
