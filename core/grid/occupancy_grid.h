#pragma once
// Log-odds occupancy grid by ray casting (Moravec and Elfes 1985; Thrun, Burgard and Fox,
// Probabilistic Robotics, 9.2): each return adds options.hit_log_odds to its cell, each cell a
// beam crosses before it (Bresenham's line between the two cells) loses
// options.miss_log_odds. Per scan a cell changes at most once and a hit wins over a miss (a
// beam grazing a wall would otherwise clear the cells of the wall the next beam hits).
// Returns beyond options.max_range_m clear up to that range and hit nothing. World frame,
// metres. Not thread-safe.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/grid/grid_map.h"
#include "core/grid/grid_options.h"

namespace parkmap {

class OccupancyGrid {
 public:
  // A grid beyond this many cells is made coarser (OccupancyGrid's resolution_m doubles) so a
  // long outdoor log stays within memory (8 bytes per cell).
  static constexpr int64_t kMaxCells = 8'000'000;

  // Covers the rectangle [min_m, max_m] of the world frame with cells of options.resolution_m
  // (doubled until at most kMaxCells), the cell lattice anchored at the world origin; all
  // cells unknown (log-odds 0). Throws std::invalid_argument when the options are invalid
  // (resolution or max range not positive, free_probability >= occupied_probability).
  OccupancyGrid(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m,
                const GridOptions& options);

  // One scan: the sensor at `sensor_m` and its returns (world frame). Cells outside the grid
  // are left out.
  void add_scan(const Eigen::Vector2d& sensor_m, const std::vector<Eigen::Vector2d>& returns_m);

  double resolution_m() const { return resolution_m_; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }
  Eigen::Vector2d origin_m() const { return origin_m_; }  // lower-left corner of cell (0, 0)
  // Log-odds of the cell holding world point p; 0 outside the grid.
  float log_odds(const Eigen::Vector2d& p) const;

  // The cells classified by options.occupied_probability and free_probability, cropped to the
  // rectangle of the cells that are not unknown plus one cell on each side (a single unknown
  // cell when every cell is unknown).
  GridMap classify() const;

 private:
  void update(int64_t cell, float delta);
  // Cell index of (ix, iy) (iy counted from the bottom), -1 outside.
  int64_t index(int64_t ix, int64_t iy) const {
    return ix < 0 || iy < 0 || ix >= cols_ || iy >= rows_ ? -1 : iy * cols_ + ix;
  }

  GridOptions options_;
  double resolution_m_ = 0.05;
  Eigen::Vector2d origin_m_ = Eigen::Vector2d::Zero();
  int cols_ = 0, rows_ = 0;
  std::vector<float> log_odds_;
  std::vector<uint32_t> stamp_;  // the last scan (1-based) that changed each cell
  uint32_t scan_ = 0;
};

}  // namespace parkmap
