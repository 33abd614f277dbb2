#pragma once
// The spatial side of the landmark store: a landmark's key starts with the grid cell of its
// mean, so "landmarks near p" is a few ordered range scans of the persistent tree, each
// O(log n + hits), instead of a walk over the whole map.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/slam/landmark.h"

namespace parkmap {

inline int32_t landmark_cell(double v_m, double cell_m) {
  // Clamped far beyond any car park, so absurd inputs cannot overflow the key.
  return static_cast<int32_t>(std::clamp(std::floor(v_m / cell_m), -1.0e9, 1.0e9));
}

// The key of a landmark with this mean and id. A landmark whose mean moves into another cell
// must be re-keyed (erase the old key, assign the new one).
inline LandmarkKey landmark_key(const Eigen::Vector3d& mean, int id, double cell_m) {
  return {landmark_cell(mean.x(), cell_m), landmark_cell(mean.y(), cell_m), id};
}

// Calls f(key, landmark) for every landmark of `map` whose mean lies within `radius_m` of
// `centre` (world frame), in key order.
template <class F>
void for_each_landmark_near(const LandmarkMap& map, const Eigen::Vector2d& centre, double radius_m,
                            double cell_m, F&& f) {
  const int32_t cx0 = landmark_cell(centre.x() - radius_m, cell_m);
  const int32_t cx1 = landmark_cell(centre.x() + radius_m, cell_m);
  const int32_t cy0 = landmark_cell(centre.y() - radius_m, cell_m);
  const int32_t cy1 = landmark_cell(centre.y() + radius_m, cell_m);
  const double r2 = radius_m * radius_m;
  for (int32_t cx = cx0; cx <= cx1; ++cx) {
    map.for_each_in(LandmarkKey{cx, cy0, INT32_MIN}, LandmarkKey{cx, cy1, INT32_MAX},
                    [&](const LandmarkKey& key, const Landmark& lm) {
                      const double dx = lm.mean.x() - centre.x(), dy = lm.mean.y() - centre.y();
                      if (dx * dx + dy * dy <= r2) f(key, lm);
                    });
  }
}

}  // namespace parkmap
