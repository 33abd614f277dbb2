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
    std::swap(in, out);
    out->n = 0;
    if (out->v.size() < 2 * in->n) return area(convex_intersection(p.polygon(), q.polygon()));
    clip_by_edge(in->v, in->n, clip[e], clip[(e + 1) % m],
                 [&](const Eigen::Vector2d& v) { out->v[out->n++] = v; });
  }
  if (out->n < 3) return 0.0;
  const double signed_area = 0.5 * shoelace_sum(out->v, out->n);
  return signed_area < 0.0 ? -signed_area : signed_area;
}

}  // namespace parkmap
