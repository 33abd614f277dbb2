#include "core/geometry/box_intersection.h"

#include <array>
#include <cstddef>
#include <utility>

namespace parkmap {
namespace {

// A convex quadrilateral clipped by the four half-planes of another keeps at most 8 vertices
// (each half-plane adds at most one); numerically degenerate inputs may add more, so a clip that
// would overflow falls back to the vector version.
constexpr size_t kCapacity = 16;

struct Ring {
  std::array<Eigen::Vector2d, kCapacity> v;
  size_t n = 0;
};

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

double box_intersection_area(const OrientedBox& p, const OrientedBox& q) {
  const auto clip = q.corners();
  const auto subject = p.corners();
  Ring rings[2];
  Ring* out = &rings[0];
  Ring* in = &rings[1];
  for (const auto& c : subject) out->v[out->n++] = c;
  const size_t m = clip.size();
  for (size_t e = 0; e < m && out->n > 0; ++e) {
    const Eigen::Vector2d& c0 = clip[e];
    const Eigen::Vector2d& c1 = clip[(e + 1) % m];
    std::swap(in, out);
    out->n = 0;
    const size_t n = in->n;
    if (out->v.size() < 2 * n) return area(convex_intersection(p.polygon(), q.polygon()));
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = in->v[i];
      const Eigen::Vector2d& b = in->v[(i + 1) % n];
      const double da = cross(c0, c1, a);
      const double db = cross(c0, c1, b);
      const bool a_in = da >= 0.0, b_in = db >= 0.0;
      if (a_in) out->v[out->n++] = a;
      if (a_in != b_in) out->v[out->n++] = a + (b - a) * (da / (da - db));
    }
  }
  if (out->n < 3) return 0.0;
  // signed_area's sum, in its order.
  double s = 0.0;
  for (size_t i = 0; i < out->n; ++i) {
    const auto& a = out->v[i];
    const auto& b = out->v[(i + 1) % out->n];
    s += a.x() * b.y() - b.x() * a.y();
  }
  const double signed_area = 0.5 * s;
  return signed_area < 0.0 ? -signed_area : signed_area;
}

}  // namespace parkmap
