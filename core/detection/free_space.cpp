#include "core/detection/free_space.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/geometry/bearing_span.h"

namespace parkmap {

BeamsThroughBox beams_through_box(const LaserScan& scan, const OrientedBox& box) {
  BeamsThroughBox out;
  if (scan.size() == 0 || scan.angle_increment_rad == 0.0) return out;
  if (box.contains({0.0, 0.0})) {
    for (int i = 0; i < scan.size(); ++i) out.valid += scan.is_valid(i) ? 1 : 0;
    return out;
  }
  // Angular extent of the box seen from the sensor (it does not contain the sensor).
  const BearingSpan span = bearing_span(box);
  const double inc = scan.angle_increment_rad;
  auto beam_of = [&](double bearing) {
    // Beam index at a bearing, unwrapped into the scan's angular range where possible.
    const double rel =
        normalize_angle(bearing - scan.angle_min_rad - 0.5 * scan.field_of_view_rad());
    return (rel + 0.5 * scan.field_of_view_rad()) / inc;
  };
  double b0 = beam_of(span.centre_rad + span.lo_rad), b1 = beam_of(span.centre_rad + span.hi_rad);
  if (inc < 0.0) std::swap(b0, b1);
  const int i0 = std::max(0, static_cast<int>(std::floor(b0)));
  const int i1 = std::min(scan.size() - 1, static_cast<int>(std::ceil(b1)));
  if (i0 > i1) return out;  // the box lies outside the field of view (e.g. behind the scanner)
  const Eigen::Vector2d o = box.pose.inverse_transform({0.0, 0.0});
  const double c = std::cos(box.pose.theta), s = std::sin(box.pose.theta);
  const double hx = 0.5 * box.length_m, hy = 0.5 * box.width_m;
  // Distance along the beam of box-frame direction (ux, uy) at which its ray enters the box
  // (infinity when it never does).
  auto entry = [&](double ux, double uy) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 2; ++k) {
      const double oo = k == 0 ? o.x() : o.y(), u = k == 0 ? ux : uy, h = k == 0 ? hx : hy;
      if (std::abs(u) < 1e-15) {
        if (std::abs(oo) > h) return std::numeric_limits<double>::infinity();
        continue;
      }
      double ta = (-h - oo) / u, tb = (h - oo) / u;
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t0 <= t1 ? t0 : std::numeric_limits<double>::infinity();
  };
  // A no-return beam next to (within kNear beams of) a beam that ends in front of the box is a
  // dropout on the surface that ends there (dark paint), not a view through the box.
  constexpr int kNear = 2;
  const int j0 = std::max(0, i0 - kNear), j1 = std::min(scan.size() - 1, i1 + kNear);
  std::vector<uint8_t> blocked(static_cast<size_t>(j1 - j0 + 1), 0);
  // Beam directions in the box frame, R(-theta) (cos a, sin a), stepped by the beam increment
  // (a rotation) rather than one sin/cos per beam: beams are visited in order.
  const double a0 = scan.angle(j0), ci = std::cos(inc), si = std::sin(inc);
  double ux = std::cos(a0) * c + std::sin(a0) * s, uy = -std::cos(a0) * s + std::sin(a0) * c;
  for (int i = j0; i <= j1; ++i) {
    if (i > j0) {
      const double rx = ux * ci - uy * si;
      uy = ux * si + uy * ci;
      ux = rx;
    }
    if (!scan.is_valid(i)) continue;
    const double t = entry(ux, uy);
    const double r = scan.ranges_m[static_cast<size_t>(i)];
    if (!(t < r) && std::isfinite(t)) blocked[static_cast<size_t>(i - j0)] = 1;
    if (i >= i0 && i <= i1 && t < r) ++out.valid;
  }
  for (int i = i0; i <= i1; ++i) {
    if (scan.is_valid(i)) continue;
    bool near_surface = false;
    for (int k = std::max(j0, i - kNear); k <= std::min(j1, i + kNear); ++k) {
      near_surface = near_surface || blocked[static_cast<size_t>(k - j0)];
    }
    out.no_return += near_surface ? 0 : 1;
  }
  return out;
}

}  // namespace parkmap
