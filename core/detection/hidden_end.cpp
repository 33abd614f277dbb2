#include "core/detection/hidden_end.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace parkmap {
namespace {

// Whether `p` (sensor frame) lies within `box` grown by `margin_m` on every side.
bool in_box(const OrientedBox& box, const Eigen::Vector2d& p, double margin_m) {
  const Eigen::Vector2d l = box.pose.inverse_transform(p);
  return std::abs(l.x()) <= 0.5 * box.length_m + margin_m &&
         std::abs(l.y()) <= 0.5 * box.width_m + margin_m;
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

// Whether the beam from the sensor (origin) through `p` enters `box` beyond `p`: `p` lies in
// front of the box on that beam and hides what is behind it (slab clipping in the box frame).
bool hides_box(const OrientedBox& box, const Eigen::Vector2d& p) {
  const Eigen::Vector2d a = box.pose.inverse_transform(Eigen::Vector2d::Zero());
  const Eigen::Vector2d d = box.pose.inverse_transform(p) - a;
  const double half[2] = {0.5 * box.length_m, 0.5 * box.width_m};
  double t_in = 0.0, t_out = 1e300;
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (std::abs(a[k]) > half[k]) return false;
      continue;
    }
    double t0 = (-half[k] - a[k]) / d[k], t1 = (half[k] - a[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  return t_in <= t_out && t_in > 1.0;
}

}  // namespace

bool end_hidden_by_structure(const Segment& side, const OrientedBox& box, const LaserScan& scan,
                             const BeamEndpoints& beams, const StructureOptions& options) {
  if (options.hidden_gap_m <= 0.0 || side.length() <= 0.0) return false;
  const Eigen::Vector2d u = side.vector() / side.length();
  const Eigen::Vector2d normal(-u.y(), u.x());
  constexpr int kLookBeams = 4;  // dropouts, returns inside the box or on the side's line
  // Only a vehicle's end is tested: a long side partly hidden by a post or a pillar standing
  // close beside it (a garage's) is common, a surface touching a car's end in front of it is
  // not (parked cars keep their distance); a recess's end wall is the box's end.
  const Eigen::Vector2d along_box = box.pose.rotation().transpose() * u;
  if (std::abs(along_box.x()) >= std::abs(along_box.y())) return false;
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
      // The side's own line going on (a split of the same surface), the box's outline or its
      // inside (a rounded corner, the car's other side, a car shorter than the model) is not
      // what hides the end.
      if (std::abs((p - e).dot(normal)) <= options.line_tolerance_m ||
          in_box(box, p, options.line_tolerance_m))
        continue;
      if ((p - e).norm() <= options.hidden_gap_m && hides_box(box, p)) return true;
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
