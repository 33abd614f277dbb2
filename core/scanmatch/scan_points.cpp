#include "core/scanmatch/scan_points.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/segment.h"

namespace parkmap {

namespace {

void simplify_range(const SurfacePolyline& line, size_t first, size_t last, double tolerance_m,
                    SurfacePolyline& out) {
  // Recursion depth is bounded by the number of vertices; scans have a few hundred.
  double worst = -1.0;
  size_t worst_i = first;
  for (size_t i = first + 1; i < last; ++i) {
    const double d = point_segment_distance(line[i], line[first], line[last]);
    if (d > worst) {
      worst = d;
      worst_i = i;
    }
  }
  if (worst > tolerance_m) {
    simplify_range(line, first, worst_i, tolerance_m, out);
    simplify_range(line, worst_i, last, tolerance_m, out);
  } else {
    out.push_back(line[last]);
  }
}

}  // namespace

SurfacePolyline simplify_polyline(const SurfacePolyline& line, double tolerance_m) {
  if (line.size() <= 2) return line;
  SurfacePolyline out{line.front()};
  simplify_range(line, 0, line.size() - 1, tolerance_m, out);
  return out;
}

namespace {

// c continues the line a -> b ahead of b, within the line tolerance plus 1 % of the gap for the
// extrapolated direction's noise.
bool continues(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
               double tolerance_m) {
  const Eigen::Vector2d u = (b - a).normalized(), e = c - b;
  return e.dot(u) > 0.0 && std::abs(u.x() * e.y() - u.y() * e.x()) <= tolerance_m + 0.01 * e.norm();
}

}  // namespace

ScanPoints extract_scan_points(const LaserScan& scan, const ScanMatchOptions& options) {
  ScanPoints out;
  const double max_range = std::min(options.max_range_m, scan.max_range_m);
  const PoseFrame mount(scan.sensor_in_robot);
  std::vector<int> beam;
  std::vector<double> range;
  for (int i = 0; i < scan.size(); ++i) {
    if (i >= static_cast<int>(scan.valid.size()) || !scan.is_valid(i)) continue;
    const double r = scan.ranges_m[static_cast<size_t>(i)];
    if (!(r >= options.min_range_m && r < max_range)) continue;
    out.returns.push_back(mount.transform(scan.point(i)));
    beam.push_back(i);
    range.push_back(r);
  }
  const std::vector<Eigen::Vector2d>& p = out.returns;
  const size_t n = p.size();
  // link[k]: returns k - 1 and k are one surface. Only beams at most two apart are linked (one
  // dropout); the breakpoint bound grows without limit as the bearing gap nears the angle.
  std::vector<uint8_t> link(n, 0), near(n, 0);
  const double lambda = options.link_min_incidence_rad;
  for (size_t k = 1; k < n; ++k) {
    const double dphi = std::abs(scan.angle_increment_rad) * (beam[k] - beam[k - 1]);
    near[k] = beam[k] - beam[k - 1] <= 2 && dphi < 0.5 * lambda;
    link[k] = near[k] && (p[k] - p[k - 1]).norm() <=
                             options.link_gap_base_m + std::min(range[k], range[k - 1]) *
                                                           std::sin(dphi) / std::sin(lambda - dphi);
  }
  // Grazing continuations, both ways along the beams: a wall running away from the sensor is
  // met near-to-far on one side of the scan and far-to-near on the other.
  const double tol = options.line_tolerance_m;
  for (size_t k = 2; k < n; ++k)
    if (!link[k] && near[k] && link[k - 1] && continues(p[k - 2], p[k - 1], p[k], tol)) link[k] = 1;
  for (size_t k = n >= 2 ? n - 2 : 0; k >= 1 && k + 1 < n; --k)
    if (!link[k] && near[k] && link[k + 1] && continues(p[k + 1], p[k], p[k - 1], tol)) link[k] = 1;

  SurfacePolyline run;
  for (size_t k = 0; k < n; ++k) {
    if (k > 0 && !link[k]) {
      out.outline.push_back(simplify_polyline(run, options.line_tolerance_m));
      run.clear();
    }
    run.push_back(p[k]);
  }
  if (!run.empty()) out.outline.push_back(simplify_polyline(run, options.line_tolerance_m));

  std::vector<Eigen::Vector2d> spaced;
  const double spacing2 = options.point_spacing_m * options.point_spacing_m;
  for (const Eigen::Vector2d& p : out.returns)
    if (spaced.empty() || (p - spaced.back()).squaredNorm() >= spacing2) spaced.push_back(p);
  const size_t cap = static_cast<size_t>(std::max(1, options.max_points));
  if (spaced.size() <= cap) {
    out.matched = std::move(spaced);
  } else {
    // An even stride over the beam order keeps the angular coverage of the whole scan.
    out.matched.reserve(cap);
    for (size_t k = 0; k < cap; ++k) out.matched.push_back(spaced[k * spaced.size() / cap]);
  }
  return out;
}

}  // namespace parkmap
