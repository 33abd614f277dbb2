#pragma once
// Vehicles confirmed between update steps (beyond the paper). FastSLAM updates only every
// slam.update_distance_m of travel, so a car that shows two sides for a metre of the drive
// (angled bays, seen between its neighbours) is observed at one update step although the
// detector accepts it in 20-30 scans; the map's min_observations (section 4) then leaves it
// out. A scan between updates whose accepted hypothesis is similar to a known landmark
// (min(f, g) > threshold, eqs. 2-3, as the rescue of 4.1) confirms that landmark; the map counts
// its update-step observations and one per mapping.confirmations_per_observation of these
// confirmations against min_observations. One for one, the lap study's recall went 0.938 ->
// 0.974, but the straight street's precision 0.94-1.00 -> 0.91-0.94: structure that the
// detector accepts scan after scan (door recesses, building corners) is confirmed as well, so
// the default takes six of them for an observation (docs/graph.md).
#include <span>
#include <vector>

#include "core/detection/detection.h"
#include "core/mapping/rescue.h"

namespace parkmap {

// The ids of `known` (sensor frame, as accepted_in_view gives them) that an accepted hypothesis
// of `detection` (sensor frame) is similar to, by min(f, g) > threshold; each accepted hypothesis
// confirms at most its most similar vehicle, each id appears once, in increasing order.
std::vector<int> confirmed_vehicles(const Detection& detection,
                                    const std::vector<AcceptedVehicle>& known, double threshold);

// Confirmations per landmark id (index = id; ids not in it have none).
class Confirmations {
 public:
  void add(std::span<const int> ids);
  int of(int id) const {
    return id >= 0 && static_cast<size_t>(id) < count_.size() ? count_[static_cast<size_t>(id)] : 0;
  }
  void clear() { count_.clear(); }

 private:
  // A vector (not a hash map): the pipeline is copied for every online solve, and a vector's
  // copy is one allocation and a memcpy.
  std::vector<int> count_;
};

}  // namespace parkmap
