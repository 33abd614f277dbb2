#pragma once
// Ground truth written by the simulator: truth.json, format "parkmap.truth/1" (DESIGN.md),
// in the world frame (origin = the first scan's pose).
#include <string>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/timed_pose.h"

namespace parkmap {

inline constexpr const char* kTruthFormat = "parkmap.truth/1";

struct Truth {
  std::vector<OrientedBox> vehicles;  // pose theta is the long axis, in (-pi/2, pi/2]
  Trajectory trajectory;              // true robot pose at each scan
};

// Throws InputError naming the file on malformed input, IoError when unreadable.
Truth load_truth_file(const std::string& path);
// Atomic write.
void save_truth_file(const std::string& path, const Truth& truth);

}  // namespace parkmap
