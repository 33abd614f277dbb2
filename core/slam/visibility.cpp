#include "core/slam/visibility.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"
#include "core/geometry/bearing_span.h"

namespace parkmap {

AngularExtent angular_extent(const OrientedBox& box) {
  AngularExtent e;
  const Eigen::Vector2d c = box.pose.translation();
  e.centre_range_m = c.norm();
  // Nearest point of the box to the sensor (the origin): clamp the origin in the box frame.
  const Eigen::Vector2d o = box.pose.inverse_transform({0.0, 0.0});
  const double hl = 0.5 * box.length_m, hw = 0.5 * box.width_m;
  const Eigen::Vector2d clamped(std::clamp(o.x(), -hl, hl), std::clamp(o.y(), -hw, hw));
  e.near_m = (o - clamped).norm();
  if (e.near_m <= 0.0) {
    e.bearing_lo_rad = -kPi;
    e.bearing_hi_rad = kPi;
    return e;
  }
  // The box does not contain the sensor: its corners' bearings do not wrap.
  const BearingSpan span = bearing_span(box);
  e.bearing_lo_rad = span.centre_rad + span.lo_rad;
  e.bearing_hi_rad = span.centre_rad + span.hi_rad;
  return e;
}

double unobstructed_fraction(const LaserScan& scan, const AngularExtent& e,
                             const std::vector<AngularExtent>& nearer, double margin_m) {
  if (scan.size() < 2 || scan.angle_increment_rad == 0.0) return 0.0;
  // Beam bearings increase (or decrease) monotonically: map the extent to an index range.
  const double a0 = scan.angle_min_rad, inc = scan.angle_increment_rad;
  const double last_index = scan.size() - 1;
  double i_lo = 0.0, i_hi = -1.0;
  bool inside = false;
  double shift = 0.0;
  // A scanner covering more than pi may see the extent one turn further round.
  for (double s : {0.0, 2.0 * kPi, -2.0 * kPi}) {
    shift = s;
    i_lo = (e.bearing_lo_rad + shift - a0) / inc;
    i_hi = (e.bearing_hi_rad + shift - a0) / inc;
    if (i_lo > i_hi) std::swap(i_lo, i_hi);
    if (i_lo >= 0.0 && i_hi <= last_index) {
      inside = true;
      break;
    }
  }
  if (!inside) return 0.0;  // not wholly inside the field of view
  const int first = static_cast<int>(std::ceil(i_lo)), last = static_cast<int>(std::floor(i_hi));
  if (first > last) return 0.0;
  const double blocking_range = e.near_m - margin_m;
  // The nearer extents that can cover a beam of [first, last]: the beams' bearings a0 + inc i -
  // shift are monotonic in i (each operation rounds monotonically), so they all lie between
  // those of the end beams, and an extent outside that interval covers none of them. The same
  // result as testing every extent at every beam, which was most of this function's time.
  const double b_first = scan.angle(first) - shift, b_last = scan.angle(last) - shift;
  const double b_min = std::min(b_first, b_last), b_max = std::max(b_first, b_last);
  thread_local std::vector<const AngularExtent*> covering;
  covering.clear();
  for (const AngularExtent& n : nearer) {
    if (n.near_m < e.near_m && n.bearing_hi_rad >= b_min && n.bearing_lo_rad <= b_max) {
      covering.push_back(&n);
    }
  }
  int open = 0;
  for (int i = first; i <= last; ++i) {
    bool blocked = scan.is_valid(i) && scan.ranges_m[static_cast<size_t>(i)] < blocking_range;
    const double bearing = scan.angle(i) - shift;  // back to the extents' turn
    for (size_t k = 0; k < covering.size() && !blocked; ++k) {
      blocked = bearing >= covering[k]->bearing_lo_rad && bearing <= covering[k]->bearing_hi_rad;
    }
    open += blocked ? 0 : 1;
  }
  return static_cast<double>(open) / (last - first + 1);
}

}  // namespace parkmap
