#pragma once
// Hand-made occupancy grids for the revisit tests.
#include <Eigen/Core>
#include <cmath>

#include "core/grid/grid_map.h"

namespace parkmap::test {

// A grid of `cols` x `rows` cells of res_m from origin, every cell `fill`.
inline GridMap make_grid(double res_m, const Eigen::Vector2d& origin, int cols, int rows,
                         uint8_t fill = GridMap::kUnknown) {
  GridMap g;
  g.resolution_m = res_m;
  g.origin_m = origin;
  g.image = cv::Mat(rows, cols, CV_8UC1, cv::Scalar(fill));
  return g;
}

// Sets the cells whose centres lie in [lo, hi] (world frame) to `value`.
inline void fill_rect(GridMap& g, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                      uint8_t value) {
  for (int row = 0; row < g.rows(); ++row) {
    for (int col = 0; col < g.cols(); ++col) {
      const Eigen::Vector2d c = g.centre(col, row);
      if (c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y()) {
        g.image.at<uint8_t>(row, col) = value;
      }
    }
  }
}

}  // namespace parkmap::test
