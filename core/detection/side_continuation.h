#pragma once
// Side continuation (issue 19, beyond the paper): a building wall or corner gives the pose
// histogram the same L as a car, and a wall piece between two doors has a car's length. What a
// car's side does not do is go on: its line ends at the car's corner, where the beams beyond it
// pass into free space. A wall's line goes on beam after beam, behind nearer objects that hide
// it, and across small gaps.
#include <vector>

#include <Eigen/Core>

#include <algorithm>

#include "core/detection/context_points.h"
#include "core/detection/detection.h"
#include "core/detection/structure_options.h"
#include "core/geometry/oriented_box.h"
#include "core/geometry/segment.h"
#include "core/scan/beam_endpoints.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

// How far (metres) the scan continues the line of `side` beyond `box` at either end of the
// segment: from each end beam the walk goes outward beam by beam; a valid return within
// line_tolerance_m of the line extends it, a return nearer than the line (an occluder) is
// skipped, a beam that passes the line (or has no echo) opens a gap, and a gap longer than
// max_gap_m, the end of the field of view, a ray parallel to the line or
// look_beams beams end the walk. The result is the larger of the two ends' reach beyond the box
// along the line, 0 where the reach stays inside it. Sensor frame, sensor at the origin. Pure.
// `beams` holds `scan`'s endpoints and directions (BeamEndpoints::of(scan) called): the walk
// runs per scan on every accepted hypothesis, so it takes no sin or cos of its own.
double side_continuation_m(const Segment& side, const LaserScan& scan, const BeamEndpoints& beams,
                           const OrientedBox& box, const StructureOptions& options);

// Takes the longest `measure(segment)` over `h`'s filtered segments into h.side_continuation_m
// and rejects `h` (RejectReason::kSideContinues) when it exceeds side_continuation_m (0: off).
template <class Measure>
void reject_continued_sides(VehicleHypothesis& h, const std::vector<Segment>& segments,
                            const StructureOptions& options, Measure measure) {
  if (options.side_continuation_m <= 0.0) return;
  for (int idx : h.filtered_segments)
    h.side_continuation_m =
        std::max(h.side_continuation_m, measure(segments[static_cast<size_t>(idx)]));
  if (h.side_continuation_m > options.side_continuation_m) {
    h.accepted = false;
    h.reason = RejectReason::kSideContinues;
  }
}

// The same in accumulated points (recent scans, this scan's sensor frame): a wall seen in pieces
// from several places is long in them even where this scan shows a car-sized piece. From the
// segment's ends outward, points within context_line_tolerance_m of its line extend it while
// the gaps between them stay below max_gap_m. Returns the larger reach beyond `box` of the two
// ends (0 inside it). Pure.
double context_continuation_m(const Segment& side, const std::vector<Eigen::Vector2d>& context,
                              const OrientedBox& box, const StructureOptions& options);
// The same on indexed points (the same result): for several sides against one context.
double context_continuation_m(const Segment& side, const ContextPoints& context,
                              const OrientedBox& box, const StructureOptions& options);

}  // namespace parkmap
