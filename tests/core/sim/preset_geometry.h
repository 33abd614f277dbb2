#pragma once
// Test helpers for the preset tests: distances between a scene's cars, walls and circles, and
// a reading of wall polylines as building outlines and rectangles. Metres.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/polygon.h"
#include "core/geometry/segment.h"
#include "core/sim/layout.h"
#include "core/sim/scene.h"

namespace parkmap::test {

inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Whether the closed segments [a, b] and [c, d] cross or touch.
inline bool segments_touch(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return point_segment_distance(c, a, b) < 1e-12 || point_segment_distance(d, a, b) < 1e-12 ||
         point_segment_distance(a, c, d) < 1e-12 || point_segment_distance(b, c, d) < 1e-12;
}

inline double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                               const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  if (segments_touch(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

// Distance from the segment [a, b] to the convex polygon `poly` (0 when they touch or the
// segment lies inside).
inline double segment_polygon_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                       const Polygon& poly) {
  if (convex_contains(poly, a) || convex_contains(poly, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best, segment_distance(a, b, poly[i], poly[(i + 1) % poly.size()]));
  }
  return best;
}

// Distance from point p to the convex polygon (0 inside).
inline double point_polygon_distance(const Eigen::Vector2d& p, const Polygon& poly) {
  if (convex_contains(poly, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best, point_segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  }
  return best;
}

// Distance between two convex polygons (0 when they overlap or touch).
inline double polygon_distance(const Polygon& a, const Polygon& b) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < a.size(); ++i) {
    best = std::min(best, segment_polygon_distance(a[i], a[(i + 1) % a.size()], b));
  }
  return best;
}

// Distance from the box to the nearest wall, square pillar (scene.walls) or circle (trees,
// round pillars) of the scene.
inline double box_structure_distance(const OrientedBox& box, const Scene& scene) {
  const Polygon poly = box.polygon();
  double best = std::numeric_limits<double>::infinity();
  for (const auto& w : scene.walls) {
    for (size_t i = 0; i + 1 < w.points.size(); ++i) {
      best = std::min(best, segment_polygon_distance(w.points[i], w.points[i + 1], poly));
    }
  }
  for (const auto& c : scene.circles) {
    best = std::min(best, std::max(0.0, point_polygon_distance(c.centre, poly) - c.radius_m));
  }
  return best;
}

// Distance from p to the nearest obstacle of the scene: car bodies, walls, pillars, trees and
// kerbs (0 inside a car).
inline double point_obstacle_distance(const Eigen::Vector2d& p, const Scene& scene) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : scene.cars)
    best = std::min(best, point_polygon_distance(p, c.box.polygon()));
  for (const auto* lines : {&scene.walls, &scene.kerbs}) {
    for (const auto& w : *lines) {
      for (size_t i = 0; i + 1 < w.points.size(); ++i) {
        best = std::min(best, point_segment_distance(p, w.points[i], w.points[i + 1]));
      }
    }
  }
  for (const auto& c : scene.circles) best = std::min(best, (p - c.centre).norm() - c.radius_m);
  return best;
}

inline bool is_closed(const Polyline& l) {
  return l.points.size() >= 4 && (l.points.front() - l.points.back()).norm() < 1e-9;
}

// A closed polyline of 4 sides at right angles, as a box (length >= width); nullopt otherwise.
inline std::optional<OrientedBox> as_rectangle(const Polyline& l) {
  if (!is_closed(l) || l.points.size() != 5) return std::nullopt;
  const auto& p = l.points;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d e0 = p[k + 1] - p[k], e1 = p[(k + 2) % 4] - p[k + 1];
    if (std::abs(e0.normalized().dot(e1.normalized())) > 1e-6) return std::nullopt;
  }
  const Eigen::Vector2d a = p[1] - p[0], b = p[2] - p[1];
  const Eigen::Vector2d centre = 0.5 * (p[0] + p[2]);
  const Eigen::Vector2d along = a.norm() >= b.norm() ? a : b;
  OrientedBox box{Pose2(centre.x(), centre.y(), std::atan2(along.y(), along.x())),
                  std::max(a.norm(), b.norm()), std::min(a.norm(), b.norm())};
  return box;
}

// A building outline read from wall polylines: open polylines chained end to start across gaps
// (doors) of at most `max_gap_m`, until the chain returns to its first point.
struct Ring {
  Polygon polygon;             // the chained points, counter-clockwise
  std::vector<double> gaps_m;  // the doors: lengths of the gaps crossed (> 1 cm)
};

inline std::vector<Ring> building_rings(const std::vector<Polyline>& walls,
                                        double max_gap_m = 1.5) {
  std::vector<size_t> open;
  for (size_t i = 0; i < walls.size(); ++i) {
    if (!is_closed(walls[i])) open.push_back(i);
  }
  std::vector<bool> used(walls.size(), false);
  std::vector<Ring> rings;
  for (size_t first : open) {
    if (used[first]) continue;
    Ring ring;
    std::vector<size_t> chain{first};
    size_t cur = first;
    bool closed = false;
    while (true) {
      const Eigen::Vector2d end = walls[cur].points.back();
      const double back_home = (walls[first].points.front() - end).norm();
      if (back_home <= max_gap_m) {
        if (back_home > 0.01) ring.gaps_m.push_back(back_home);
        closed = true;
        break;
      }
      std::optional<size_t> next;
      double next_d = max_gap_m;
      for (size_t j : open) {
        const double d = (walls[j].points.front() - end).norm();
        if (!used[j] && j != first && std::find(chain.begin(), chain.end(), j) == chain.end() &&
            d <= next_d) {
          next = j;
          next_d = d;
        }
      }
      if (!next) break;
      if (next_d > 0.01) ring.gaps_m.push_back(next_d);
      chain.push_back(*next);
      cur = *next;
    }
    if (!closed) continue;
    for (size_t i : chain) {
      used[i] = true;
      for (const auto& p : walls[i].points) {
        if (ring.polygon.empty() || (ring.polygon.back() - p).norm() > 1e-9) {
          ring.polygon.push_back(p);
        }
      }
    }
    if ((ring.polygon.front() - ring.polygon.back()).norm() < 1e-9) ring.polygon.pop_back();
    if (signed_area(ring.polygon) < 0) std::reverse(ring.polygon.begin(), ring.polygon.end());
    rings.push_back(ring);
  }
  return rings;
}

// The ring's corners: vertices where the outline turns by more than 20 degrees (door gaps and
// collinear points dropped), with the signed turn (+ convex, - concave for a CCW outline).
struct Corner {
  Eigen::Vector2d at;
  double turn_rad;
};

inline std::vector<Corner> corners_of(const Polygon& poly) {
  std::vector<Corner> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d in = (poly[i] - poly[(i + n - 1) % n]).normalized();
    const Eigen::Vector2d outd = (poly[(i + 1) % n] - poly[i]).normalized();
    const double turn = std::atan2(cross2(in, outd), in.dot(outd));
    if (std::abs(turn) > 20.0 * 3.14159265358979 / 180.0) out.push_back({poly[i], turn});
  }
  return out;
}

// Whether p lies inside the (possibly concave) polygon: even-odd rule.
inline bool polygon_contains(const Polygon& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace parkmap::test
