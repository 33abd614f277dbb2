#pragma once
// Attached structure (issue 19, beyond the paper): a porch, an annex or a bay of a facade has a
// car's size and a car's L, but it is built onto the wall: the scan runs from its side straight
// onto a long surface, with no gap. A parked car stands free: beyond its corners the beams pass
// into the gap around it before they reach anything else.
#include <vector>

#include "core/detection/context_points.h"
#include "core/detection/detection.h"
#include "core/detection/structure_options.h"

namespace parkmap {

struct Attachment {
  int segment = -1;       // index into the segments; -1: none
  double length_m = 0.0;  // its length
  // It runs along the box's far long side (attached_behind): parallel to the axis within 15 deg,
  // from a junction at least 3/4 of the box's width behind the seen long side.
  bool behind = false;
};

// The segment of `segments` that is not one of `h`'s filtered segments and continues one of them
// without a gap (its end within attach_gap_m, plus attach_spacing_ratio times the wider beam
// spacing of the two, of theirs, its end beam within 2 beams), the longest against its threshold
// (attach_length_threshold_m). `h.box`: the box it is tested against. Sensor frame, sensor at the
// origin. Pure.
Attachment attachment(const VehicleHypothesis& h, const std::vector<Segment>& segments,
                      const StructureOptions& options);

// The length an attached surface must reach to make the box structure: attach_min_length_m,
// or attach_behind_min_length_m (when > 0) for one along the box's far long side. <= 0: never.
double attach_length_threshold_m(bool behind, const StructureOptions& options);

// Rejects `h` as attached to structure (RejectReason::kAttached) when h.attached_m reaches
// attach_length_threshold_m(h.attached_behind) (attach_min_length_m > 0).
void reject_attached(VehicleHypothesis& h, const StructureOptions& options);

// The length (m) of the surface the attached segment `s` is part of, as the accumulated points
// of recent scans (this scan's sensor frame) show it: how far its line, continued through them
// (side_continuation.h: context_line_tolerance_m, max_gap_m), reaches beyond `box`. One scan may
// show a car-sized piece of a facade (the field of view ends, a nearer object hides the rest);
// the scans before saw more of it. Pure.
double attached_in_context_m(const Segment& s, const ContextPoints& context, const OrientedBox& box,
                             const StructureOptions& options);

}  // namespace parkmap
