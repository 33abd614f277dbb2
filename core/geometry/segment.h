#pragma once
// A line segment fitted to laser points, in the frame its points are given in.
#include <Eigen/Core>
#include <cmath>

namespace parkmap {

struct Segment {
  Eigen::Vector2d a{0.0, 0.0};  // first endpoint (lower beam index)
  Eigen::Vector2d b{0.0, 0.0};  // second endpoint
  int first_beam = -1;          // beam indices of the supporting points, inclusive
  int last_beam = -1;
  int cluster = -1;  // index of the cluster the segment came from

  Eigen::Vector2d vector() const { return b - a; }
  double length() const { return (b - a).norm(); }
  Eigen::Vector2d midpoint() const { return 0.5 * (a + b); }
  // Direction of a -> b in radians, (-pi, pi].
  double angle() const { return std::atan2(b.y() - a.y(), b.x() - a.x()); }
  // 2D cross product of the two segment vectors (used by vehicle support, eq. 1).
  double cross(const Segment& o) const {
    const Eigen::Vector2d u = vector(), v = o.vector();
    return u.x() * v.y() - u.y() * v.x();
  }
};

// Distance from point p to the closed segment [a, b].
inline double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                     const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (a + t * ab - p).norm();
}

}  // namespace parkmap
