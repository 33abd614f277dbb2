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
  log_odds_.assign(n, 0);
  stamp_.assign(n, 0);
  const auto thousandths = [](double v) { return static_cast<int>(std::lround(v * kScale)); };
  hit_ = thousandths(options.hit_log_odds);
  miss_ = thousandths(options.miss_log_odds);
  limit_ = std::min(thousandths(options.max_log_odds), 32767);
}

void OccupancyGrid::update(int64_t cell, int delta) {
  const auto i = static_cast<size_t>(cell);
  stamp_[i] = scan_;
  log_odds_[i] = static_cast<int16_t>(std::clamp(log_odds_[i] + delta, -limit_, limit_));
}

void OccupancyGrid::next_scan() {
  if (++scan_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), uint16_t{0});
    scan_ = 1;
  }
}

int64_t OccupancyGrid::cell_x(double x) const {
  return static_cast<int64_t>(std::floor((x - origin_m_.x()) / resolution_m_));
}

int64_t OccupancyGrid::cell_y(double y) const {
  return static_cast<int64_t>(std::floor((y - origin_m_.y()) / resolution_m_));
}

void OccupancyGrid::clear_ray(int64_t x0, int64_t y0, const Eigen::Vector2d& end, bool to_end) {
  const int64_t x1 = cell_x(end.x()), y1 = cell_y(end.y());
  // Bresenham from the sensor's cell to the end's: max(|dx|, |dy|) steps, and the end cell. A
  // ray with both ends in the grid lies in it (the grid is convex): then no cell needs the
  // bounds test.
  const int64_t dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int64_t sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  const int64_t steps = std::max(dx, -dy) + (to_end ? 1 : 0);
  const bool inside = index(x0, y0) >= 0 && index(x1, y1) >= 0;
  int64_t err = dx + dy, x = x0, y = y0, c = y0 * cols_ + x0;
  for (int64_t k = 0; k < steps; ++k) {
    if ((inside || index(x, y) >= 0) && stamp_[static_cast<size_t>(c)] != scan_) update(c, -miss_);
    const int64_t e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x += sx;
      c += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y += sy;
      c += sy * cols_;
    }
  }
}

void OccupancyGrid::add_scan(const Eigen::Vector2d& sensor_m,
                             const std::vector<Eigen::Vector2d>& returns_m,
                             const std::vector<Eigen::Vector2d>& free_ends_m) {
  next_scan();
  const double max_range = options_.max_range_m;
  // Hits first, so that no beam of this scan clears a cell another beam of it hit.
  for (const Eigen::Vector2d& p : returns_m) {
    if ((p - sensor_m).norm() > max_range) continue;
    const int64_t c = index(cell_x(p.x()), cell_y(p.y()));
    if (c >= 0 && stamp_[static_cast<size_t>(c)] != scan_) update(c, hit_);
  }
  const int64_t x0 = cell_x(sensor_m.x()), y0 = cell_y(sensor_m.y());
  // Up to a return, not its cell; a return beyond the range clears up to the range, end cell
  // included (no return there).
  for (const Eigen::Vector2d& p : returns_m) {
    const Eigen::Vector2d d = p - sensor_m;
    const double r = d.norm();
    if (r > max_range)
      clear_ray(x0, y0, sensor_m + d * (max_range / r), true);
    else
      clear_ray(x0, y0, p, false);
  }
  for (const Eigen::Vector2d& p : free_ends_m) clear_ray(x0, y0, p, true);
}

float OccupancyGrid::log_odds(const Eigen::Vector2d& p) const {
  const int64_t c = index(cell_x(p.x()), cell_y(p.y()));
  return c < 0 ? 0.0f : static_cast<float>(log_odds_[static_cast<size_t>(c)] / kScale);
}

GridMap OccupancyGrid::classify() const {
  const double occupied = kScale * log_odds_of(options_.occupied_probability);
  const double free =
      options_.free_probability > 0.0 ? kScale * log_odds_of(options_.free_probability) : -HUGE_VAL;
  // The rectangle of known cells (iy from the bottom).
  int min_x = cols_, min_y = rows_, max_x = -1, max_y = -1;
  for (int iy = 0; iy < rows_; ++iy) {
    for (int ix = 0; ix < cols_; ++ix) {
      const int l =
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
      const int l = log_odds_[static_cast<size_t>(iy) * static_cast<size_t>(cols_) +
                              static_cast<size_t>(min_x + col)];
      out[col] = l > occupied ? GridMap::kOccupied : l < free ? GridMap::kFree : GridMap::kUnknown;
    }
  }
  return g;
}

}  // namespace parkmap
