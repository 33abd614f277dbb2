#pragma once
// Area of the intersection of two oriented boxes, without allocating: the overlap f of eq. 2
// (paper, section 4.1) is computed for many box pairs per scan (rescue, the map merge's
// conflicts, overlapping hypotheses), and the general convex_intersection (polygon.h) allocates
// a vector per clip edge, about ten allocations per pair (the profile of session 6 in
// tests/bench/profile.md). The same Sutherland-Hodgman clip on fixed arrays: the same vertices
// in the same order, so the same area bit for bit as area(convex_intersection(p.polygon(),
// q.polygon())).
#include "core/geometry/oriented_box.h"

namespace parkmap {

double box_intersection_area(const OrientedBox& p, const OrientedBox& q);

// The cheap rejection before the clip: boxes whose centres are at least the sum of their half
// diagonals apart cannot overlap. diag_*: each box's diagonal, std::hypot(length, width),
// passed in so that a caller testing many pairs computes it once per box.
inline bool may_overlap(const OrientedBox& p, double diag_p_m, const OrientedBox& q,
                        double diag_q_m) {
  const double reach = 0.5 * (diag_p_m + diag_q_m);
  return (p.pose.translation() - q.pose.translation()).squaredNorm() < reach * reach;
}

}  // namespace parkmap
