#include "core/scanmatch/scan_points.h"

#include <algorithm>

#include "core/geometry/segment.h"

namespace parkmap {

namespace {

void simplify_range(const Polyline& line, size_t first, size_t last, double tolerance_m,
                    Polyline& out) {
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

Polyline simplify_polyline(const Polyline& line, double tolerance_m) {
  if (line.size() <= 2) return line;
  Polyline out{line.front()};
  simplify_range(line, 0, line.size() - 1, tolerance_m, out);
  return out;
}

ScanPoints extract_scan_points(const LaserScan& scan, const ScanMatchOptions& options) {
  ScanPoints out;
  const double max_range = std::min(options.max_range_m, scan.max_range_m);
  const PoseFrame mount(scan.sensor_in_robot);
  Polyline run;
  double prev_range = 0.0;
  const auto close_run = [&] {
    if (!run.empty()) out.outline.push_back(simplify_polyline(run, options.line_tolerance_m));
    run.clear();
  };
  for (int i = 0; i < scan.size(); ++i) {
    if (i >= static_cast<int>(scan.valid.size()) || !scan.is_valid(i)) continue;
    const double r = scan.ranges_m[static_cast<size_t>(i)];
    if (!(r >= options.min_range_m && r < max_range)) continue;
    const Eigen::Vector2d p = mount.transform(scan.point(i));
    if (!run.empty()) {
      const double gap = (p - run.back()).norm();
      if (gap > options.link_gap_base_m + options.link_gap_per_m * std::min(r, prev_range))
        close_run();
    }
    run.push_back(p);
    out.returns.push_back(p);
    prev_range = r;
  }
  close_run();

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
