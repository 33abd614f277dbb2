#include "core/geometry/polygon.h"

namespace parkmap {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

double signed_area(const Polygon& poly) {
  double s = 0.0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % n];
    s += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * s;
}

Polygon convex_intersection(const Polygon& subject, const Polygon& clip) {
  Polygon out = subject;
  const size_t m = clip.size();
  for (size_t e = 0; e < m && !out.empty(); ++e) {
    const Eigen::Vector2d& c0 = clip[e];
    const Eigen::Vector2d& c1 = clip[(e + 1) % m];
    Polygon in;
    in.swap(out);
    const size_t n = in.size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& p = in[i];
      const Eigen::Vector2d& q = in[(i + 1) % n];
      const double dp = cross(c0, c1, p);
      const double dq = cross(c0, c1, q);
      const bool p_in = dp >= 0.0, q_in = dq >= 0.0;
      if (p_in) out.push_back(p);
      // The edge p-q crosses the clip line: add the crossing point.
      if (p_in != q_in) out.push_back(p + (q - p) * (dp / (dp - dq)));
    }
  }
  if (out.size() < 3) out.clear();
  return out;
}

bool convex_contains(const Polygon& poly, const Eigen::Vector2d& p) {
  const size_t n = poly.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    if (cross(poly[i], poly[(i + 1) % n], p) < 0.0) return false;
  }
  return true;
}

}  // namespace parkmap
