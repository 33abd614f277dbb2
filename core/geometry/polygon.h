#pragma once
// Convex polygons: area and exact intersection (used by the similarity f of eq. 2).
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace parkmap {

using Polygon = std::vector<Eigen::Vector2d>;  // vertices in counter-clockwise order

// Signed area (positive for counter-clockwise vertex order), square metres.
double signed_area(const Polygon& poly);
inline double area(const Polygon& poly) {
  const double a = signed_area(poly);
  return a < 0.0 ? -a : a;
}

// Shoelace sum over n vertices v[0..n-1] (twice the signed area), for any random-access
// container of Eigen::Vector2d; signed_area and box_intersection_area share it.
template <class V>
double shoelace_sum(const V& v, size_t n) {
  double s = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % n];
    s += p.x() * q.y() - q.x() * p.y();
  }
  return s;
}

// One Sutherland-Hodgman step: the n vertices of `in` clipped to the left of the directed line
// c0 -> c1 (inside for a counter-clockwise clip polygon), each kept or new vertex passed to
// emit(point) in order. convex_intersection and box_intersection_area share it.
template <class V, class Emit>
void clip_by_edge(const V& in, size_t n, const Eigen::Vector2d& c0, const Eigen::Vector2d& c1,
                  Emit emit) {
  const auto side = [&](const Eigen::Vector2d& a) {
    return (c1.x() - c0.x()) * (a.y() - c0.y()) - (c1.y() - c0.y()) * (a.x() - c0.x());
  };
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = in[i];
    const Eigen::Vector2d& q = in[(i + 1) % n];
    const double dp = side(p), dq = side(q);
    const bool p_in = dp >= 0.0, q_in = dq >= 0.0;
    if (p_in) emit(p);
    // The edge p-q crosses the clip line: add the crossing point.
    if (p_in != q_in) emit(Eigen::Vector2d(p + (q - p) * (dp / (dp - dq))));
  }
}

// Intersection of two convex counter-clockwise polygons (Sutherland-Hodgman clipping, exact for
// convex inputs). Returns an empty polygon when they do not overlap.
Polygon convex_intersection(const Polygon& subject, const Polygon& clip);

// Whether p lies inside or on the boundary of a convex counter-clockwise polygon.
bool convex_contains(const Polygon& poly, const Eigen::Vector2d& p);

}  // namespace parkmap
