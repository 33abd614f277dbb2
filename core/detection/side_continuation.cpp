#include "core/detection/side_continuation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace parkmap {
namespace {

// The largest t >= 0 such that origin + t * dir lies in `box` (dir a unit vector), or 0 when
// the line does not meet the box from there: where a line leaves the box (slab clipping).
double exit_along(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                  const OrientedBox& box) {
  const PoseFrame frame(box.pose);
  const Eigen::Vector2d o = frame.inverse_transform(origin);
  const Eigen::Vector2d d(frame.c * dir.x() + frame.s * dir.y(),
                          -frame.s * dir.x() + frame.c * dir.y());
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  const double half[2] = {0.5 * box.length_m, 0.5 * box.width_m};
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (std::abs(o[i]) > half[i]) return 0.0;
      continue;
    }
    double t0 = (-half[i] - o[i]) / d[i], t1 = (half[i] - o[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  return hi >= lo ? std::max(hi, 0.0) : 0.0;
}

// Walks from beam `end` in direction `step` (+1/-1) along the line through `a` with unit
// direction `dir`, where `out` (+1/-1) is the sign of the coordinate that grows outward. Returns
// the reach: the outward coordinate of the last return on the line.
double walk(int end, int step, const Eigen::Vector2d& a, const Eigen::Vector2d& dir, double out,
            const LaserScan& scan, const BeamEndpoints& beams, const StructureOptions& o) {
  const Eigen::Vector2d n(-dir.y(), dir.x());
  const double line_offset = a.dot(n);  // the line: {p : p . n = line_offset}
  double reach = out * (beams.point(end) - a).dot(dir);
  for (int k = 1; k <= o.look_beams; ++k) {
    const int i = end + k * step;
    if (i < 0 || i >= scan.size()) break;  // the field of view ends
    const Eigen::Vector2d u = beams.direction(i);
    const double un = u.dot(n);
    // Where the ray meets the line; a ray parallel to it or meeting it behind the sensor sees
    // no more of the line.
    if (std::abs(un) < 1e-6) break;
    const double lambda = line_offset / un;
    if (lambda <= 0.0) break;
    const double crossing = out * (lambda * u - a).dot(dir);
    if (scan.is_valid(i)) {
      const Eigen::Vector2d& p = beams.point(i);
      if (std::abs(p.dot(n) - line_offset) <= o.line_tolerance_m) {
        reach = std::max(reach, out * (p - a).dot(dir));
        continue;
      }
      // Nearer than the line: something in front hides it, the line may go on behind.
      if (scan.ranges_m[static_cast<size_t>(i)] < lambda) continue;
    }
    // The beam passes the line (or has no echo): a gap in it.
    if (crossing - reach > o.max_gap_m) break;
  }
  return reach;
}

}  // namespace

double context_continuation_m(const Segment& side, const std::vector<Eigen::Vector2d>& context,
                              const OrientedBox& box, const StructureOptions& options) {
  return context_continuation_m(side, ContextPoints(context), box, options);
}

double context_continuation_m(const Segment& side, const ContextPoints& context,
                              const OrientedBox& box, const StructureOptions& options) {
  if (side.length() <= 0.0 || context.empty()) return 0.0;
  const Eigen::Vector2d dir = side.vector().normalized();
  const Eigen::Vector2d n(-dir.y(), dir.x());
  // Coordinates along the line (from a) of the points on it, beyond either end of the segment.
  // The index visits the points near the line in another order than the list has them; sorted
  // below, the distances give the same reach.
  const double len = side.length();
  std::vector<double> before, after;  // distances beyond a (towards -dir) and beyond b
  context.for_each_near_line(side.a, dir, options.context_line_tolerance_m,
                             [&](const Eigen::Vector2d& p) {
                               const Eigen::Vector2d d = p - side.a;
                               if (std::abs(d.dot(n)) > options.context_line_tolerance_m) return;
                               const double t = d.dot(dir);
                               if (t < 0.0) before.push_back(-t);
                               if (t > len) after.push_back(t - len);
                             });
  const double worst_a = chain_reach(before, options.max_gap_m) - exit_along(side.a, -dir, box);
  const double worst_b = len + chain_reach(after, options.max_gap_m) - exit_along(side.a, dir, box);
  return std::max({0.0, worst_a, worst_b});
}

double side_continuation_m(const Segment& side, const LaserScan& scan, const BeamEndpoints& beams,
                           const OrientedBox& box, const StructureOptions& options) {
  if (side.first_beam < 0 || side.last_beam < side.first_beam || side.length() <= 0.0) return 0.0;
  const Eigen::Vector2d dir = side.vector().normalized();
  double worst = 0.0;
  // The end at first_beam lies towards -dir (a is the first endpoint), last_beam towards +dir.
  for (const int end : {side.first_beam, side.last_beam}) {
    const bool first = end == side.first_beam;
    const double out = first ? -1.0 : 1.0;
    const int step = first ? -1 : 1;
    const double reach = walk(end, step, side.a, dir, out, scan, beams, options);
    // Where the line leaves the box, in the same outward coordinate from a.
    const double exit = exit_along(side.a, out * dir, box);
    worst = std::max(worst, reach - exit);
  }
  return worst;
}

}  // namespace parkmap
