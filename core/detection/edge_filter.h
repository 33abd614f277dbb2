#pragma once
// Edge filtering (paper section 3.2): selects the segments relevant to one vehicle hypothesis,
// i.e. those lying between an inner and an outer bounding box oriented as the hypothesis and
// connected, endpoint to endpoint, to the segment with the endpoint nearest to the sensor.
// (The paper keeps "the set of line segments" between the boxes; a segment that only crosses
// the valid area is not kept, see min_inside_fraction.)
#include <vector>

#include "core/detection/gating_options.h"
#include "core/geometry/oriented_box.h"
#include "core/geometry/segment.h"

namespace parkmap {

struct FilteredEdges {
  std::vector<int> segments;    // indices into the input segments, in growth order
  std::vector<Segment> pieces;  // their parts between the boxes (what eq. 1 uses)
  double unconnected_m = 0.0;   // length between the boxes of relevant segments not reached
};

// Length of `s` over the number of beam steps it spans (last_beam - first_beam, at least 1);
// 0 when its beams are unknown (-1).
double mean_point_spacing(const Segment& s);

// The parts of `s` inside `outer` and outside `inner` (0, 1 or 2 pieces; inner must lie inside
// outer and share its pose). Pieces keep s's beam range and cluster.
std::vector<Segment> clip_between_boxes(const Segment& s, const OrientedBox& inner,
                                        const OrientedBox& outer);

// Sensor at the origin of the frame of `segments` and `outer`. A segment is relevant when at
// least min_inside_fraction of its length lies between the boxes (only that part is kept) and
// its mean_point_spacing is at most max_point_spacing_m (when that is > 0). The
// seed is the segment whose part between the boxes has the endpoint nearest to the sensor;
// growth adds any segment with a part whose endpoint lies within endpoint_join_m of an endpoint
// of a part already kept, until none is left. Pure function.
FilteredEdges filter_edges(const std::vector<Segment>& segments, const OrientedBox& inner,
                           const OrientedBox& outer, const GatingOptions& options);

}  // namespace parkmap
