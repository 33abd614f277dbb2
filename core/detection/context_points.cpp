#include "core/detection/context_points.h"

#include <algorithm>
#include <cmath>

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

}  // namespace parkmap
