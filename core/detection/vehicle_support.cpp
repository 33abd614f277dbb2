#include "core/detection/vehicle_support.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/detection/edge_filter.h"
#include "core/detection/free_space.h"
#include "core/detection/pose_refinement.h"
#include "core/geometry/angle.h"

namespace parkmap {

double vehicle_support(const std::vector<Segment>& pieces, const VehicleModelOptions& vehicle) {
  double sum = 0.0;
  for (size_t i = 0; i < pieces.size(); ++i) {
    for (size_t j = i + 1; j < pieces.size(); ++j) sum += std::abs(pieces[i].cross(pieces[j]));
  }
  return sum / (vehicle.length_m * vehicle.width_m);
}

bool one_side_only(const std::vector<Segment>& pieces, double axis_rad, double tolerance_rad) {
  bool along = false, across = false;
  for (const auto& p : pieces) {
    const double d = std::abs(axis_diff(p.angle(), axis_rad));
    const bool is_along = d < tolerance_rad;
    // From pi/4 on every piece is one side or the other: the paper's split, tie included.
    const bool is_across = tolerance_rad >= 0.25 * kPi ? !is_along : d > 0.5 * kPi - tolerance_rad;
    along = along || is_along;
    across = across || is_across;
  }
  return !(along && across);
}

void gate_hypothesis(VehicleHypothesis& h, const LaserScan& scan,
                     const std::vector<Segment>& segments, const VehicleModelOptions& vehicle,
                     const GatingOptions& options) {
  h.inner_box = h.box.scaled(options.inner_ratio);
  h.outer_box = h.box.scaled(options.outer_ratio);
  FilteredEdges edges = filter_edges(segments, h.inner_box, h.outer_box, options);
  h.filtered_segments = std::move(edges.segments);
  h.filtered_pieces = std::move(edges.pieces);
  h.unconnected_m = edges.unconnected_m;
  h.support = vehicle_support(h.filtered_pieces, vehicle);
  if (h.filtered_pieces.empty()) {
    h.reason = RejectReason::kNoSegmentsBetweenBoxes;
  } else if (one_side_only(h.filtered_pieces, h.box.pose.theta,
                           deg2rad(options.side_tolerance_deg))) {
    h.reason = RejectReason::kOneSideOnly;
  } else if (!(h.support > options.support_threshold)) {
    h.reason = RejectReason::kSupportBelowThreshold;
  } else {
    h.reason = RejectReason::kNone;
    if (options.refine_pose) {
      std::pair<bool, bool> to_end;
      h.box = refine_vehicle_pose(h, segments, scan, vehicle, options, &to_end);
      std::tie(h.length_to_end, h.width_to_end) = to_end;
    }
    if (options.free_space_length_ratio > 0.0) {
      const OrientedBox core{h.box.pose, h.box.length_m * options.free_space_length_ratio,
                             h.box.width_m * options.free_space_width_ratio};
      const BeamsThroughBox through = beams_through_box(scan, core);
      h.beams_through = through.valid;
      h.no_return_beams = through.no_return;
      if (through.valid > options.max_see_through_beams) h.reason = RejectReason::kSeenThrough;
    }
  }
  // Whether the (refined) box centre lies within the field of view: a box centred outside it, e.g.
  // beside and behind the scanner, has an interior that no beam can check (reject_overlapping).
  if (scan.size() > 0) {
    const double bearing = std::atan2(h.box.pose.y, h.box.pose.x);
    const double first = scan.angle(0), last = scan.angle(scan.size() - 1);
    h.centre_in_view = bearing >= std::min(first, last) && bearing <= std::max(first, last);
  }
  h.accepted = h.reason == RejectReason::kNone;
}

}  // namespace parkmap
