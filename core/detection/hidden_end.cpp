#include "core/detection/hidden_end.h"

#include <cmath>

namespace parkmap {
namespace {

// Whether `p` (sensor frame) lies within `box`.
bool in_box(const OrientedBox& box, const Eigen::Vector2d& p) {
  const Eigen::Vector2d l = box.pose.inverse_transform(p);
  return std::abs(l.x()) <= 0.5 * box.length_m && std::abs(l.y()) <= 0.5 * box.width_m;
}

// How far `box`'s edge goes on past `end` (sensor frame) in the direction `dir` (unit, sensor
// frame): along the box axis `dir` is nearest to, from end's coordinate to the box's half size.
double edge_beyond(const OrientedBox& box, const Eigen::Vector2d& end, const Eigen::Vector2d& dir) {
  const Eigen::Vector2d e = box.pose.inverse_transform(end);
  const Eigen::Vector2d d = box.pose.rotation().transpose() * dir;
  const bool along_length = std::abs(d.x()) >= std::abs(d.y());
  const double coord = along_length ? e.x() : e.y();
  const double sign = (along_length ? d.x() : d.y()) >= 0.0 ? 1.0 : -1.0;
  const double half = 0.5 * (along_length ? box.length_m : box.width_m);
  return half - sign * coord;
}

}  // namespace

bool end_hidden_by_structure(const Segment& side, const OrientedBox& box, const LaserScan& scan,
                             const BeamEndpoints& beams, const StructureOptions& options) {
  if (options.hidden_gap_m <= 0.0 || side.length() <= 0.0) return false;
  const Eigen::Vector2d u = side.vector() / side.length();
  const Eigen::Vector2d normal(-u.y(), u.x());
  constexpr int kLookBeams = 3;  // dropouts, returns inside the box or on the side's line
  for (int end = 0; end < 2; ++end) {
    const Eigen::Vector2d e = end == 0 ? side.a : side.b;
    const Eigen::Vector2d outward = end == 0 ? Eigen::Vector2d(-u) : u;
    // A side seen to (about) its corner is not hidden; the threshold leaves room for cars
    // shorter or narrower than the model's box.
    if (edge_beyond(box, e, outward) <= options.hidden_min_m) continue;
    const int step = end == 0 ? -1 : 1;
    const int start = end == 0 ? side.first_beam : side.last_beam;
    for (int k = 1, i = start + step; k <= kLookBeams && i >= 0 && i < scan.size();
         ++k, i += step) {
      if (!scan.is_valid(i)) continue;
      const Eigen::Vector2d& p = beams.point(i);
      // The side's own line going on (a split of the same surface) or the box's own inside
      // (a rounded corner, a car shorter than the model) is not what hides the end.
      if (std::abs((p - e).dot(normal)) <= options.line_tolerance_m || in_box(box, p)) continue;
      if ((p - e).norm() <= options.hidden_gap_m) return true;
      break;  // the first return off the line decides
    }
  }
  return false;
}

void reject_hidden_ends(VehicleHypothesis& h, const std::vector<Segment>& segments,
                        const LaserScan& scan, const BeamEndpoints& beams,
                        const StructureOptions& options) {
  if (!h.accepted || options.hidden_gap_m <= 0.0) return;
  for (int idx : h.filtered_segments) {
    if (end_hidden_by_structure(segments[static_cast<size_t>(idx)], h.box, scan, beams, options)) {
      h.accepted = false;
      h.reason = RejectReason::kHiddenEnd;
      return;
    }
  }
}

}  // namespace parkmap
