#pragma once
// Log-odds occupancy grid by ray casting (Moravec and Elfes 1985; Thrun, Burgard and Fox,
// Probabilistic Robotics, 9.2): each return adds options.hit_log_odds to its cell, each cell a
// beam crosses before it (Bresenham's line between the two cells) loses
// options.miss_log_odds. Per scan a cell changes at most once and a hit wins over a miss (a
// beam grazing a wall would otherwise clear the cells of the wall the next beam hits).
// Returns beyond options.max_range_m clear up to that range and hit nothing; beams without a
// return clear up to where the caller says (grid_builder.h: options.no_return_free_m). World
// frame, metres. Not thread-safe.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/grid/grid_map.h"
#include "core/grid/grid_options.h"

namespace parkmap {

class OccupancyGrid {
 public:
  // A grid beyond this many cells is made coarser (OccupancyGrid's resolution_m doubles) so a
  // long outdoor log stays within memory (4 bytes per cell).
  static constexpr int64_t kMaxCells = 8'000'000;

  // Covers the rectangle [min_m, max_m] of the world frame with cells of options.resolution_m
  // (doubled until at most kMaxCells), the cell lattice anchored at the world origin; all
  // cells unknown (log-odds 0). Throws std::invalid_argument when the options are invalid
  // (resolution or max range not positive, free_probability >= occupied_probability).
  OccupancyGrid(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m,
                const GridOptions& options);

  // One scan: the sensor at `sensor_m`, its returns and, for its beams without a return, the
  // points up to which they are free (world frame). Cells outside the grid are left out.
  void add_scan(const Eigen::Vector2d& sensor_m, const std::vector<Eigen::Vector2d>& returns_m,
                const std::vector<Eigen::Vector2d>& free_ends_m = {});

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
  void update(int64_t cell, int delta);
  int64_t cell_x(double x) const;
  int64_t cell_y(double y) const;
  // A miss in each cell from cell (x0, y0) towards `end`, the end's cell too when to_end.
  void clear_ray(int64_t x0, int64_t y0, const Eigen::Vector2d& end, bool to_end);
  void next_scan();
  // Cell index of (ix, iy) (iy counted from the bottom), -1 outside.
  int64_t index(int64_t ix, int64_t iy) const {
    return ix < 0 || iy < 0 || ix >= cols_ || iy >= rows_ ? -1 : iy * cols_ + ix;
  }

  GridOptions options_;
  double resolution_m_ = 0.05;
  Eigen::Vector2d origin_m_ = Eigen::Vector2d::Zero();
  int cols_ = 0, rows_ = 0;
  // Log-odds in thousandths (options' values rounded to them; |max_log_odds| <= 30 fits).
  static constexpr double kScale = 1000.0;
  std::vector<int16_t> log_odds_;
  // The last scan that changed each cell, counted from 1 and restarting (with every stamp
  // cleared) when the count would wrap.
  std::vector<uint16_t> stamp_;
  uint16_t scan_ = 0;
  int hit_ = 0, miss_ = 0, limit_ = 0;  // options' log-odds in thousandths
};

}  // namespace parkmap
