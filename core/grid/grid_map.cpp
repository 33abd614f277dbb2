#include "core/grid/grid_map.h"

#include <cmath>

namespace parkmap {

uint8_t GridMap::at(const Eigen::Vector2d& p) const {
  if (image.empty()) return kUnknown;
  const double col = std::floor((p.x() - origin_m.x()) / resolution_m);
  const double from_bottom = std::floor((p.y() - origin_m.y()) / resolution_m);
  if (col < 0.0 || from_bottom < 0.0 || col >= cols() || from_bottom >= rows()) return kUnknown;
  return image.at<uint8_t>(rows() - 1 - static_cast<int>(from_bottom), static_cast<int>(col));
}

int GridMap::count(uint8_t value) const {
  int n = 0;
  for (int r = 0; r < rows(); ++r) {
    const uint8_t* row = image.ptr<uint8_t>(r);
    for (int c = 0; c < cols(); ++c) n += row[c] == value ? 1 : 0;
  }
  return n;
}

}  // namespace parkmap
