#pragma once
// Ground truth written by the simulator: truth.json, format "parkmap.truth/1" (DESIGN.md),
// in the world frame (origin = the first scan's pose).
//
// Keys beyond the first version are optional (files without them stay readable):
//   vehicles[i].class   "car" | "van" (vehicle_class.h)
//   vehicles[i].dark    true for dark paint (absent: false)
//   bays                every bay of the layout's rows, row by row: {"row", "bay" (index in the
//                       row), "x_m", "y_m", "theta_rad", "length_m", "width_m" (the nominal bay
//                       box, scene.h SceneBay), "occupied", "vehicle" (index in vehicles, -1
//                       when empty)}
//   revisit             only in a revisit's truth (simulate --revisit-of): {"of" (the first
//                       visit's truth file), "churn", "churn_seed", "stayed": [[i_first, i], ...]
//                       (a first-visit vehicle still parked, exactly where it was, and its index
//                       here), "left": [i_first, ...] (first-visit vehicles gone), "arrived":
//                       [i, ...] (vehicles here that the first visit's bays did not hold),
//                       "empty_bays": [k, ...] (indices in bays of the bays empty now)}
// Indices i_first count in the first visit's truth "vehicles", i and k in this file's.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/timed_pose.h"
#include "core/sim/vehicle_class.h"

namespace parkmap {

inline constexpr const char* kTruthFormat = "parkmap.truth/1";

struct TruthBay {
  OrientedBox box;  // nominal bay box (scene.h SceneBay)
  int row = 0;
  int index = 0;     // bay index within the row
  int vehicle = -1;  // index in Truth::vehicles, -1: empty
};

// How a revisit's car park differs from the first visit's (simulate --revisit-of).
struct TruthRevisit {
  std::string of;  // the first visit's truth file as given
  double churn = 0.0;
  uint64_t churn_seed = 0;
  std::vector<std::pair<int, int>> stayed;  // (index in the first visit, index here)
  std::vector<int> left;                    // indices in the first visit's vehicles
  std::vector<int> arrived;                 // indices in this truth's vehicles
};

struct Truth {
  std::vector<OrientedBox> vehicles;  // pose theta is the long axis, in (-pi/2, pi/2]
  // The class of vehicles[i] (same order). May be shorter than vehicles (a Truth made by hand):
  // a vehicle without an entry is classified by its length alone, as is one whose truth.json
  // entry has no "class" (files written before classes existed stay readable).
  std::vector<VehicleClass> classes;
  // Dark paint of vehicles[i]; may be shorter (missing entries: not dark).
  std::vector<uint8_t> dark;
  std::vector<TruthBay> bays;  // empty: a layout without rows or a file written before bays
  std::optional<TruthRevisit> revisit;
  Trajectory trajectory;  // true robot pose at each scan
};

// vehicles[i]'s class: classes[i], or by its length when classes has no entry i.
VehicleClass truth_class(const Truth& truth, size_t i);

// Throws InputError naming the file on malformed input, IoError when unreadable.
Truth load_truth_file(const std::string& path);
// Atomic write.
void save_truth_file(const std::string& path, const Truth& truth);

}  // namespace parkmap
