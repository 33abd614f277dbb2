#pragma once
// Thinning a point stream to the first point in each cell_m square (drawing scan points,
// structure.csv): insert(p) is true when p's cell had no point yet. The cell key is exact for
// cell indices below 2^31 in magnitude (5 cm cells: 100,000 km). Not thread-safe.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <unordered_set>

namespace parkmap {

class CellThinning {
 public:
  explicit CellThinning(double cell_m) : cell_m_(cell_m) {}
  bool insert(const Eigen::Vector2d& p) {
    const auto ix = static_cast<int64_t>(std::floor(p.x() / cell_m_));
    const auto iy = static_cast<int64_t>(std::floor(p.y() / cell_m_));
    return cells_.insert((ix << 32) ^ (iy & 0xffffffff)).second;
  }

 private:
  double cell_m_;
  std::unordered_set<int64_t> cells_;
};

}  // namespace parkmap
