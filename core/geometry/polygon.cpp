#include "core/geometry/polygon.h"

namespace parkmap {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

double signed_area(const Polygon& poly) { return 0.5 * shoelace_sum(poly, poly.size()); }

Polygon convex_intersection(const Polygon& subject, const Polygon& clip) {
  Polygon out = subject;
  const size_t m = clip.size();
  for (size_t e = 0; e < m && !out.empty(); ++e) {
    Polygon in;
    in.swap(out);
    clip_by_edge(in, in.size(), clip[e], clip[(e + 1) % m],
                 [&](const Eigen::Vector2d& p) { out.push_back(p); });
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
