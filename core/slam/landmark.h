#pragma once
// A FastSLAM landmark: one small EKF in the world frame (origin = the first scan's pose, paper
// section 1) plus its existence evidence. Vehicles are (x, y, theta) with theta the long axis
// modulo pi; point landmarks (tree trunks, issue 10) use only (x, y). Both live in the same
// record so that particles, the map builder and the studio need not know which kind they hold.
#include <Eigen/Core>
#include <compare>
#include <cstdint>

#include "core/slam/persistent_map.h"

namespace parkmap {

struct Landmark {
  // Birth-event id: every particle that starts a landmark from the same observation of the same
  // scan gives it the same id, so ids name data-association groups (paper, section 4).
  int id = -1;
  int dim = 3;  // 3: vehicle (x, y, theta); 2: point (x, y); only the top-left dim block is used
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // world frame; vehicle theta in (-pi/2, pi/2]
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double log_odds = 0.0;  // existence evidence (observed vs. expected in view but unseen)
  int observations = 0;   // updates received, the creating one included
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;  // time of the latest observation
  double support = 0.0;      // best normalised vehicle support seen (eq. 1); trees: diameter m
  // Vehicles: mean of the measured lengths / widths (0 samples: unknown), vehicle_size.h.
  double length_m = 0.0;
  double width_m = 0.0;
  int length_samples = 0;
  int width_samples = 0;
  // ... and the sums of their squared deviations from those means (Welford), for the map's std.
  double length_m2 = 0.0;
  double width_m2 = 0.0;
  // The view (bearing from the landmark to the sensor, world frame, and range) of the last
  // observation the filter used (landmark_decorrelation.h).
  double view_bearing_rad = 0.0;
  double view_range_m = 0.0;
};

// Where a landmark is stored: the grid cell of its mean (cx major, then cy), then the id. Cells
// make spatial queries a few ordered range scans of the tree; a landmark whose mean moves into
// another cell is re-keyed.
struct LandmarkKey {
  int32_t cx = 0;
  int32_t cy = 0;
  int32_t id = 0;
  auto operator<=>(const LandmarkKey&) const = default;
};

// Deterministic treap priority (splitmix64 of the key): reproducible tree shapes.
inline uint64_t treap_priority(const LandmarkKey& k) {
  uint64_t z = (static_cast<uint64_t>(static_cast<uint32_t>(k.cx)) << 32) ^
               static_cast<uint64_t>(static_cast<uint32_t>(k.cy)) ^
               (static_cast<uint64_t>(static_cast<uint32_t>(k.id)) * 0x9E3779B97F4A7C15ULL);
  z += 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// One particle's landmarks. Copies share structure (persistent_map.h).
using LandmarkMap = PersistentMap<LandmarkKey, Landmark>;

}  // namespace parkmap
