#pragma once
// Ground truth written by the simulator: truth.json, format "parkmap.truth/1" (DESIGN.md),
// in the world frame (origin = the first scan's pose).
#include <string>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/timed_pose.h"
#include "core/sim/vehicle_class.h"

namespace parkmap {

inline constexpr const char* kTruthFormat = "parkmap.truth/1";

struct Truth {
  std::vector<OrientedBox> vehicles;  // pose theta is the long axis, in (-pi/2, pi/2]
  // The class of vehicles[i] (same order). May be shorter than vehicles (a Truth made by hand):
  // a vehicle without an entry is classified by its length alone, as is one whose truth.json
  // entry has no "class" (files written before classes existed stay readable).
  std::vector<VehicleClass> classes;
  Trajectory trajectory;  // true robot pose at each scan
};

// vehicles[i]'s class: classes[i], or by its length when classes has no entry i.
VehicleClass truth_class(const Truth& truth, size_t i);

// Throws InputError naming the file on malformed input, IoError when unreadable.
Truth load_truth_file(const std::string& path);
// Atomic write.
void save_truth_file(const std::string& path, const Truth& truth);

}  // namespace parkmap
