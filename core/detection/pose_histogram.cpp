#include "core/detection/pose_histogram.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace parkmap {

HistogramGrid HistogramGrid::from(const HistogramOptions& options) {
  HistogramGrid g;
  g.range_m = options.range_m;
  g.xy_resolution_m = options.xy_resolution_m;
  g.nx = g.ny = static_cast<int>(std::ceil(2.0 * options.range_m / options.xy_resolution_m));
  g.ntheta = std::max(1, static_cast<int>(std::lround(kPi / options.theta_resolution_rad)));
  g.theta_resolution_rad = kPi / g.ntheta;
  return g;
}

int HistogramGrid::ix_of(double x_m) const {
  return static_cast<int>(std::floor((x_m + range_m) / xy_resolution_m));
}
int HistogramGrid::iy_of(double y_m) const {
  return static_cast<int>(std::floor((y_m + range_m) / xy_resolution_m));
}
int HistogramGrid::it_of(double theta_rad) const {
  const int it =
      static_cast<int>(std::floor((normalize_axis(theta_rad) + 0.5 * kPi) / theta_resolution_rad));
  return ((it % ntheta) + ntheta) % ntheta;  // theta = pi/2 wraps to the first cell
}

float HistogramSlice::max_value() const {
  return values.empty() ? 0.0f : *std::max_element(values.begin(), values.end());
}

void PoseHistogram::add_tile(int it, int tx, int ty, const float* values) {
  keys_.push_back(key(it, tx, ty));
  values_.insert(values_.end(), values, values + kTile * kTile);
}

void PoseHistogram::finalize() {
  by_key_.resize(keys_.size());
  std::iota(by_key_.begin(), by_key_.end(), 0u);
  std::sort(by_key_.begin(), by_key_.end(),
            [&](uint32_t a, uint32_t b) { return keys_[a] < keys_[b]; });
}

float PoseHistogram::value(int ix, int iy, int it) const {
  if (!grid_.contains(ix, iy) || it < 0 || it >= grid_.ntheta) return 0.0f;
  const int64_t k = key(it, ix / kTile, iy / kTile);
  const auto pos = std::lower_bound(by_key_.begin(), by_key_.end(), k,
                                    [&](uint32_t t, int64_t kk) { return keys_[t] < kk; });
  if (pos == by_key_.end() || keys_[*pos] != k) return 0.0f;
  return values_[static_cast<size_t>(*pos) * kTile * kTile + (iy % kTile) * kTile + ix % kTile];
}

float PoseHistogram::value_at(const Pose2& pose) const {
  return value(grid_.ix_of(pose.x), grid_.iy_of(pose.y), grid_.it_of(pose.theta));
}

void PoseHistogram::copy_tile_into(size_t tile, HistogramSlice& slice, bool take_max) const {
  const int64_t k = keys_[tile];
  const int tx = static_cast<int>(k % tiles_x());
  const int ty = static_cast<int>((k / tiles_x()) % tiles_y());
  const float* v = values_.data() + tile * kTile * kTile;
  for (int r = 0; r < kTile; ++r) {
    const int iy = ty * kTile + r;
    if (iy >= grid_.ny) break;
    for (int c = 0; c < kTile; ++c) {
      const int ix = tx * kTile + c;
      if (ix >= grid_.nx) break;
      float& out = slice.values[static_cast<size_t>(iy) * grid_.nx + ix];
      const float x = v[r * kTile + c];
      out = take_max ? std::max(out, x) : x;
    }
  }
}

HistogramSlice PoseHistogram::max_over_theta() const {
  HistogramSlice s{grid_, std::vector<float>(static_cast<size_t>(grid_.nx) * grid_.ny, 0.0f)};
  for (size_t t = 0; t < keys_.size(); ++t) copy_tile_into(t, s, true);
  return s;
}

HistogramSlice PoseHistogram::at_theta(double theta_rad) const {
  HistogramSlice s{grid_, std::vector<float>(static_cast<size_t>(grid_.nx) * grid_.ny, 0.0f)};
  const int64_t per_theta = static_cast<int64_t>(tiles_x()) * tiles_y();
  const int it = grid_.it_of(theta_rad);
  for (size_t t = 0; t < keys_.size(); ++t) {
    if (keys_[t] / per_theta == it) copy_tile_into(t, s, false);
  }
  return s;
}

}  // namespace parkmap
