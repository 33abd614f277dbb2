#pragma once
// The pose histogram over Z = (x, y, theta) of the Bayesian program (paper section 3.1, figs.
// 2-3), kept for inspection (the studio's histogram view, tests). Values are log-domain:
//   H(Z) = sum_i log(max(P([M_i = 1] | [V = 1] Z S_i), eps) / eps)
//        = log P([V = 1] | [M = 1] S Z) - log K - n log eps,
// so an empty cell (no compatible segment) is 0. Only the filled 8x8 tiles are stored.
// Immutable after construction by PoseHistogramBuilder; safe to share between threads.
#include <cstdint>
#include <vector>

#include "core/detection/histogram_options.h"
#include "core/geometry/pose2.h"

namespace parkmap {

// Cell geometry: x, y in [-range, range] (sensor frame), theta (long axis, modulo pi) in
// [-pi/2, pi/2) with ntheta cells of pi/ntheta each.
struct HistogramGrid {
  int nx = 0, ny = 0, ntheta = 0;
  double range_m = 0.0;
  double xy_resolution_m = 0.0;
  double theta_resolution_rad = 0.0;

  static HistogramGrid from(const HistogramOptions& options);
  double x(int ix) const { return -range_m + (ix + 0.5) * xy_resolution_m; }
  double y(int iy) const { return -range_m + (iy + 0.5) * xy_resolution_m; }
  double theta(int it) const { return -0.5 * kPi + (it + 0.5) * theta_resolution_rad; }
  // Cell index containing a coordinate (may be out of [0, n) for points outside the grid).
  int ix_of(double x_m) const;
  int iy_of(double y_m) const;
  int it_of(double theta_rad) const;  // theta modulo pi, always in [0, ntheta)
  bool contains(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < nx && iy < ny; }
};

// A 2D view of the histogram: values[iy * nx + ix] at cell centres grid.x(ix), grid.y(iy).
struct HistogramSlice {
  HistogramGrid grid;
  std::vector<float> values;
  float at(int ix, int iy) const { return values[static_cast<size_t>(iy) * grid.nx + ix]; }
  float max_value() const;
};

class PoseHistogram {
 public:
  static constexpr int kTile = 8;  // tiles of kTile x kTile cells at one theta

  explicit PoseHistogram(const HistogramGrid& grid) : grid_(grid) {}
  const HistogramGrid& grid() const { return grid_; }

  // The value of one cell (0 when nothing was filled there).
  float value(int ix, int iy, int it) const;
  // The value of the cell containing `pose` (theta taken modulo pi).
  float value_at(const Pose2& pose) const;
  // For the studio: the maximum over theta of each (x, y) cell, and the slice at one theta.
  HistogramSlice max_over_theta() const;
  HistogramSlice at_theta(double theta_rad) const;
  // Number of stored (filled) cells, a multiple of kTile^2.
  size_t stored_cells() const { return values_.size(); }

  // Builder interface: stores one tile's kTile^2 values (row-major) at (it, tx, ty); each tile
  // is added at most once. finalize() must be called before any lookup.
  void add_tile(int it, int tx, int ty, const float* values);
  void finalize();

 private:
  int64_t key(int it, int tx, int ty) const {
    return (static_cast<int64_t>(it) * tiles_y() + ty) * tiles_x() + tx;
  }
  int tiles_x() const { return (grid_.nx + kTile - 1) / kTile; }
  int tiles_y() const { return (grid_.ny + kTile - 1) / kTile; }
  void copy_tile_into(size_t tile, HistogramSlice& slice, bool take_max) const;

  HistogramGrid grid_;
  std::vector<int64_t> keys_;     // per tile, in insertion order
  std::vector<float> values_;     // kTile^2 per tile
  std::vector<uint32_t> by_key_;  // tile indices sorted by key (after finalize)
};

}  // namespace parkmap
