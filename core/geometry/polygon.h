#pragma once
// Convex polygons: area and exact intersection (used by the similarity f of eq. 2).
#include <Eigen/Core>
#include <vector>

namespace parkmap {

using Polygon = std::vector<Eigen::Vector2d>;  // vertices in counter-clockwise order

// Signed area (positive for counter-clockwise vertex order), square metres.
double signed_area(const Polygon& poly);
inline double area(const Polygon& poly) {
  const double a = signed_area(poly);
  return a < 0.0 ? -a : a;
}

// Intersection of two convex counter-clockwise polygons (Sutherland-Hodgman clipping, exact for
// convex inputs). Returns an empty polygon when they do not overlap.
Polygon convex_intersection(const Polygon& subject, const Polygon& clip);

// Whether p lies inside or on the boundary of a convex counter-clockwise polygon.
bool convex_contains(const Polygon& poly, const Eigen::Vector2d& p);

}  // namespace parkmap
