#include "core/detection/context_points.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parkmap {

ContextPoints::ContextPoints(const std::vector<Eigen::Vector2d>& points, double cell_m)
    : cell_m_(cell_m), inv_cell_(1.0 / cell_m) {
  if (points.empty()) return;
  Eigen::Vector2d lo = points.front(), hi = points.front();
  for (const Eigen::Vector2d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  origin_ = lo;
  cols_ = col(hi.x()) + 1;
  rows_ = row(hi.y()) + 1;
  // Counting sort by cell (row-major): two passes, no per-cell allocation.
  std::vector<int> of(points.size());
  start_.assign(static_cast<size_t>(cols_) * static_cast<size_t>(rows_) + 1, 0);
  for (size_t k = 0; k < points.size(); ++k) {
    of[k] = static_cast<int>(cell(clamp_x(col(points[k].x())), clamp_y(row(points[k].y()))));
    ++start_[static_cast<size_t>(of[k]) + 1];
  }
  for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  std::vector<int> next(start_.begin(), start_.end() - 1);
  points_.resize(points.size());
  for (size_t k = 0; k < points.size(); ++k)
    points_[static_cast<size_t>(next[static_cast<size_t>(of[k])]++)] = points[k];
}

// The values are binned by max_gap_m instead of sorted (a wall's line has thousands: 30 scans
// of it): within a bin no gap exceeds it, so the chain needs only each bin's smallest and
// largest value, in bin order. Where rounding puts two values of a bin more than max_gap_m
// apart, or the bins would be many, they are sorted.
double chain_reach(std::vector<double>& values, double max_gap_m) {
  const auto sorted_reach = [&] {
    std::sort(values.begin(), values.end());
    double r = 0.0;
    for (double t : values) {
      if (t - r > max_gap_m) break;
      r = t;
    }
    return r;
  };
  if (values.size() < 32 || max_gap_m <= 0.0) return sorted_reach();
  const double top = *std::max_element(values.begin(), values.end());
  const double bins_d = std::floor(top / max_gap_m) + 1.0;
  if (!(bins_d <= 4.0 * static_cast<double>(values.size()))) return sorted_reach();
  const size_t bins = static_cast<size_t>(bins_d);
  std::vector<double> lo(bins, std::numeric_limits<double>::infinity());
  std::vector<double> hi(bins, -std::numeric_limits<double>::infinity());
  for (double t : values) {
    const size_t b = std::min(bins - 1, static_cast<size_t>(t / max_gap_m));
    lo[b] = std::min(lo[b], t);
    hi[b] = std::max(hi[b], t);
  }
  double r = 0.0;
  for (size_t b = 0; b < bins; ++b) {
    if (lo[b] > hi[b]) continue;                           // empty
    if (hi[b] - lo[b] > max_gap_m) return sorted_reach();  // a gap inside it, by rounding
    if (lo[b] - r > max_gap_m) break;
    r = hi[b];
  }
  return r;
}

}  // namespace parkmap
