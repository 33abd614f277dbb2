#pragma once
// Accumulated context points (recent scans, in one scan's sensor frame) bucketed on a uniform
// grid, for the structure checks that ask per hypothesis which points lie near a line or in a
// box (side_continuation.h, inside_seen.h): a pass over the cells a query touches instead of over
// all of the points (thousands: 30 scans of up to 361 returns) once per side and per box.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace parkmap {

// The reach of a chain from 0 through `values` (>= 0, any order; reordered) in increasing
// order, each step at most max_gap_m: the largest value reached before the first larger gap, 0
// for none. The same as walking them sorted, in linear time for many values.
double chain_reach(std::vector<double>& values, double max_gap_m);

class ContextPoints {
 public:
  // `points`: any frame, metres. cell_m > 0: the bucket size (queries visit whole cells).
  explicit ContextPoints(const std::vector<Eigen::Vector2d>& points, double cell_m = 1.0);

  bool empty() const { return points_.empty(); }
  int size() const { return static_cast<int>(points_.size()); }

  // Calls f(p) for every point p with |n . (p - a)| <= tolerance_m, n the unit normal of the
  // unit direction `dir`, and for some more points near that band (never one twice): a superset
  // for the caller to test exactly. Points are visited in an unspecified order.
  template <class F>
  void for_each_near_line(const Eigen::Vector2d& a, const Eigen::Vector2d& dir, double tolerance_m,
                          F f) const {
    for_each_cell_near_line(a, dir, tolerance_m, [&](int first, int last) {
      for (int k = first; k < last; ++k) f(points_[static_cast<size_t>(k)]);
    });
  }

  // Calls f(p) for every point in [lo, hi] and for some more near it (never one twice).
  template <class F>
  void for_each_in_rect(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, F f) const {
    if (points_.empty()) return;
    const int x0 = clamp_x(col(lo.x())), x1 = clamp_x(col(hi.x()));
    const int y0 = clamp_y(row(lo.y())), y1 = clamp_y(row(hi.y()));
    for (int y = y0; y <= y1; ++y)
      for (int k = start_[cell(x0, y)]; k < start_[cell(x1, y) + 1]; ++k)
        f(points_[static_cast<size_t>(k)]);
  }

 private:
  // Calls g(first, last) for the point ranges of the cells the band touches.
  template <class G>
  void for_each_cell_near_line(const Eigen::Vector2d& a, const Eigen::Vector2d& dir,
                               double tolerance_m, G g) const;
  // Unclamped cell column of x, row of y (|x|, |y| well within int range times cell_m).
  int col(double x) const { return static_cast<int>(std::floor((x - origin_.x()) * inv_cell_)); }
  int row(double y) const { return static_cast<int>(std::floor((y - origin_.y()) * inv_cell_)); }
  int clamp_x(int c) const { return c < 0 ? 0 : (c >= cols_ ? cols_ - 1 : c); }
  int clamp_y(int r) const { return r < 0 ? 0 : (r >= rows_ ? rows_ - 1 : r); }
  size_t cell(int x, int y) const {
    return static_cast<size_t>(y) * static_cast<size_t>(cols_) + static_cast<size_t>(x);
  }

  double cell_m_, inv_cell_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // lower corner of cell (0, 0)
  int cols_ = 0, rows_ = 0;
  std::vector<int> start_;  // cell c's points are points_[start_[c], start_[c + 1]), row-major
  std::vector<Eigen::Vector2d> points_;
};

template <class G>
void ContextPoints::for_each_cell_near_line(const Eigen::Vector2d& a, const Eigen::Vector2d& dir,
                                            double tolerance_m, G g) const {
  if (points_.empty()) return;
  const Eigen::Vector2d n(-dir.y(), dir.x());
  const double offset = n.dot(a);
  // A margin far above rounding, far below a cell: the cells found are a superset.
  const double tol = tolerance_m + 1e-6;
  // Walk along the axis the line is closer to; across it the band spans a few cells.
  const bool by_columns = std::abs(n.y()) >= std::abs(n.x());
  const int along = by_columns ? cols_ : rows_;
  const double nu = by_columns ? n.x() : n.y();  // normal's component along the walk
  const double nv = by_columns ? n.y() : n.x();  // ... and across it (|nv| >= 1/sqrt(2))
  const double u0 = by_columns ? origin_.x() : origin_.y();
  const double v0 = by_columns ? origin_.y() : origin_.x();
  const int across = by_columns ? rows_ : cols_;
  for (int i = 0; i < along; ++i) {
    // On the strip u in [u_lo, u_hi] the band's v = (offset -+ tol - nu u) / nv.
    const double u_lo = u0 + i * cell_m_, u_hi = u_lo + cell_m_;
    double v_min = 1e300, v_max = -1e300;
    for (const double u : {u_lo, u_hi})
      for (const double t : {-tol, tol}) {
        const double v = (offset + t - nu * u) / nv;
        v_min = std::min(v_min, v);
        v_max = std::max(v_max, v);
      }
    int j0 = static_cast<int>(std::floor((v_min - v0) * inv_cell_));
    int j1 = static_cast<int>(std::floor((v_max - v0) * inv_cell_));
    if (j1 < 0 || j0 >= across) continue;
    j0 = std::max(j0, 0);
    j1 = std::min(j1, across - 1);
    if (by_columns) {
      for (int j = j0; j <= j1; ++j) g(start_[cell(i, j)], start_[cell(i, j) + 1]);
    } else {
      // Cells j0..j1 of row i are consecutive in the row-major order.
      g(start_[cell(j0, i)], start_[cell(j1, i) + 1]);
    }
  }
}

}  // namespace parkmap
