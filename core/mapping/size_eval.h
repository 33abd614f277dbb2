#pragma once
// Accuracy of the map vehicles' sizes and classes against truth (issue 19 part 2), over the
// pairs evaluate_map matched: the length error where the length was measured (RMSE, and for
// the truth's vans apart), and how often the class is right.
#include <utility>
#include <vector>

#include "core/mapping/vehicle_map.h"
#include "core/sim/truth.h"

namespace parkmap {

struct SizeEval {
  int matched = 0;             // pairs looked at
  int length_measured = 0;     // ... whose map vehicle has a measured length
  double length_rmse_m = 0.0;  // over those
  double width_rmse_m = 0.0;   // over the pairs with a measured width
  int width_measured = 0;
  int vans = 0;           // pairs whose truth vehicle is a van
  int vans_measured = 0;  // ... with a measured length
  double van_length_rmse_m = 0.0;
  int class_correct = 0;  // map class equals the truth's (unknown counts as wrong)
  int class_unknown = 0;
  int vans_correct = 0;
  double class_accuracy() const { return matched ? double(class_correct) / matched : 1.0; }
  double van_accuracy() const { return vans ? double(vans_correct) / vans : 1.0; }
};

SizeEval evaluate_sizes(const std::vector<MapVehicle>& map, const Truth& truth,
                        const std::vector<std::pair<int, int>>& pairs);

}  // namespace parkmap
