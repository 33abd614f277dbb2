#include "core/grid/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace parkmap {

namespace {

double log_odds_of(double p) { return std::log(p / (1.0 - p)); }

}  // namespace

OccupancyGrid::OccupancyGrid(const Eigen::Vector2d& min_m, const Eigen::Vector2d& max_m,
                             const GridOptions& options)
    : options_(options), resolution_m_(options.resolution_m) {
  if (!(options.resolution_m > 0.0) || !(options.max_range_m > 0.0) ||
      !(options.free_probability < options.occupied_probability)) {
    throw std::invalid_argument(
        "occupancy grid: resolution and max range must be positive and free_probability below "
        "occupied_probability");
  }
  const Eigen::Vector2d lo = min_m.cwiseMin(max_m), hi = min_m.cwiseMax(max_m);
  for (;;) {
    // Anchored at the world origin: the same cell holds the same place whatever the bounds.
    const double x0 = std::floor(lo.x() / resolution_m_), y0 = std::floor(lo.y() / resolution_m_);
    const double cols = std::floor(hi.x() / resolution_m_) - x0 + 1.0;
    const double rows = std::floor(hi.y() / resolution_m_) - y0 + 1.0;
    if (cols * rows <= static_cast<double>(kMaxCells)) {
      origin_m_ = resolution_m_ * Eigen::Vector2d(x0, y0);
      cols_ = static_cast<int>(cols);
      rows_ = static_cast<int>(rows);
      break;
    }
    resolution_m_ *= 2.0;
  }
  const auto n = static_cast<size_t>(cols_) * static_cast<size_t>(rows_);
  log_odds_.assign(n, 0.0f);
  stamp_.assign(n, 0);
}

void OccupancyGrid::update(int64_t cell, float delta) {
  const auto i = static_cast<size_t>(cell);
  stamp_[i] = scan_;
  const auto limit = static_cast<float>(options_.max_log_odds);
  log_odds_[i] = std::clamp(log_odds_[i] + delta, -limit, limit);
}

void OccupancyGrid::add_scan(const Eigen::Vector2d& sensor_m,
                             const std::vector<Eigen::Vector2d>& returns_m) {
  ++scan_;
  const auto cell_x = [&](double x) {
    return static_cast<int64_t>(std::floor((x - origin_m_.x()) / resolution_m_));
  };
  const auto cell_y = [&](double y) {
    return static_cast<int64_t>(std::floor((y - origin_m_.y()) / resolution_m_));
  };
  const double max_range = options_.max_range_m;
  // Hits first, so that no beam of this scan clears a cell another beam of it hit.
  for (const Eigen::Vector2d& p : returns_m) {
    if ((p - sensor_m).norm() > max_range) continue;
    const int64_t c = index(cell_x(p.x()), cell_y(p.y()));
    if (c >= 0 && stamp_[static_cast<size_t>(c)] != scan_)
      update(c, static_cast<float>(options_.hit_log_odds));
  }
  const auto miss = static_cast<float>(-options_.miss_log_odds);
  const int64_t x0 = cell_x(sensor_m.x()), y0 = cell_y(sensor_m.y());
  for (const Eigen::Vector2d& p : returns_m) {
    const Eigen::Vector2d d = p - sensor_m;
    const double r = d.norm();
    const bool clipped = r > max_range;
    const Eigen::Vector2d end = clipped ? Eigen::Vector2d(sensor_m + d * (max_range / r)) : p;
    const int64_t x1 = cell_x(end.x()), y1 = cell_y(end.y());
    // Bresenham from the sensor's cell to the end's, the end cell itself only when clipped
    // (free space up to the range, no return there).
    const int64_t dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int64_t sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int64_t err = dx + dy, x = x0, y = y0;
    for (;;) {
      const bool last = x == x1 && y == y1;
      if (last && !clipped) break;
      const int64_t c = index(x, y);
      if (c >= 0 && stamp_[static_cast<size_t>(c)] != scan_) update(c, miss);
      if (last) break;
      const int64_t e2 = 2 * err;
      if (e2 >= dy) {
        err += dy;
        x += sx;
      }
      if (e2 <= dx) {
        err += dx;
        y += sy;
      }
    }
  }
}

float OccupancyGrid::log_odds(const Eigen::Vector2d& p) const {
  const auto ix = static_cast<int64_t>(std::floor((p.x() - origin_m_.x()) / resolution_m_));
  const auto iy = static_cast<int64_t>(std::floor((p.y() - origin_m_.y()) / resolution_m_));
  const int64_t c = index(ix, iy);
  return c < 0 ? 0.0f : log_odds_[static_cast<size_t>(c)];
}

GridMap OccupancyGrid::classify() const {
  const double occupied = log_odds_of(options_.occupied_probability);
  const double free =
      options_.free_probability > 0.0 ? log_odds_of(options_.free_probability) : -HUGE_VAL;
  // The rectangle of known cells (iy from the bottom).
  int min_x = cols_, min_y = rows_, max_x = -1, max_y = -1;
  for (int iy = 0; iy < rows_; ++iy) {
    for (int ix = 0; ix < cols_; ++ix) {
      const float l =
          log_odds_[static_cast<size_t>(iy) * static_cast<size_t>(cols_) + static_cast<size_t>(ix)];
      if (l > occupied || l < free) {
        min_x = std::min(min_x, ix);
        max_x = std::max(max_x, ix);
        min_y = std::min(min_y, iy);
        max_y = std::max(max_y, iy);
      }
    }
  }
  GridMap g;
  g.resolution_m = resolution_m_;
  if (max_x < 0) {
    g.origin_m = origin_m_;
    g.image = cv::Mat(1, 1, CV_8UC1, cv::Scalar(GridMap::kUnknown));
    return g;
  }
  min_x = std::max(0, min_x - 1);
  min_y = std::max(0, min_y - 1);
  max_x = std::min(cols_ - 1, max_x + 1);
  max_y = std::min(rows_ - 1, max_y + 1);
  g.origin_m = origin_m_ + resolution_m_ * Eigen::Vector2d(min_x, min_y);
  const int w = max_x - min_x + 1, h = max_y - min_y + 1;
  g.image = cv::Mat(h, w, CV_8UC1, cv::Scalar(GridMap::kUnknown));
  for (int row = 0; row < h; ++row) {
    const int iy = max_y - row;
    uint8_t* out = g.image.ptr<uint8_t>(row);
    for (int col = 0; col < w; ++col) {
      const float l = log_odds_[static_cast<size_t>(iy) * static_cast<size_t>(cols_) +
                                static_cast<size_t>(min_x + col)];
      out[col] = l > occupied ? GridMap::kOccupied : l < free ? GridMap::kFree : GridMap::kUnknown;
    }
  }
  return g;
}

}  // namespace parkmap
