#pragma once
// An occupancy grid as ROS map_server stores it (grid.png + grid.yaml, core/io/grid_files.h):
// an 8-bit grey image with one pixel per cell, 254 free, 0 occupied, 205 unknown. Row 0 is the
// top of the map (largest y), column 0 its left (smallest x). Pixel (col, row) covers world
// x in [origin.x + col * r, origin.x + (col + 1) * r) and
// y in [origin.y + (rows - 1 - row) * r, origin.y + (rows - row) * r) for r = resolution_m.
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core/mat.hpp>

namespace parkmap {

struct GridMap {
  static constexpr uint8_t kFree = 254;
  static constexpr uint8_t kOccupied = 0;
  static constexpr uint8_t kUnknown = 205;

  cv::Mat image;  // CV_8UC1, values kFree, kOccupied or kUnknown
  double resolution_m = 0.05;
  Eigen::Vector2d origin_m = Eigen::Vector2d::Zero();  // lower-left corner, world frame

  int cols() const { return image.cols; }
  int rows() const { return image.rows; }
  double width_m() const { return cols() * resolution_m; }
  double height_m() const { return rows() * resolution_m; }
  Eigen::Vector2d max_corner_m() const { return origin_m + Eigen::Vector2d(width_m(), height_m()); }
  // The value of the cell holding world point p, kUnknown outside the grid.
  uint8_t at(const Eigen::Vector2d& p) const;
  // World position of the centre of pixel (col, row).
  Eigen::Vector2d centre(int col, int row) const {
    return origin_m + resolution_m * Eigen::Vector2d(col + 0.5, rows() - row - 0.5);
  }
  int count(uint8_t value) const;
};

}  // namespace parkmap
