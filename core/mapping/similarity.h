#pragma once
// Similarity of two vehicle hypotheses (paper, section 4.1), each bounded in [0, 1]:
//   f = 2 Area(P n Q) / (Area(P) + Area(Q))   (eq. 2, exact intersection of the rectangles)
//   g = 1 - |sin(theta_P - theta_Q)|         (eq. 3)
// and the two are similar when min(f, g) > threshold.
#include "core/geometry/box_intersection.h"  // may_overlap
#include "core/geometry/oriented_box.h"

namespace parkmap {

// Eq. 2: 1 for identical boxes, 0 for disjoint ones. Both boxes in the same frame.
double overlap_similarity(const OrientedBox& p, const OrientedBox& q);

// Eq. 3: 1 for parallel axes, 0 for perpendicular ones (axes modulo pi).
double angle_similarity(double theta_p_rad, double theta_q_rad);

// min(f, g).
double similarity(const OrientedBox& p, const OrientedBox& q);

}  // namespace parkmap
