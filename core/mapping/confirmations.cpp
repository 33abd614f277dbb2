#include "core/mapping/confirmations.h"

#include <algorithm>
#include <cmath>

#include "core/mapping/similarity.h"

namespace parkmap {

std::vector<int> confirmed_vehicles(const Detection& detection,
                                    const std::vector<AcceptedVehicle>& known, double threshold) {
  std::vector<int> ids;
  for (const VehicleHypothesis& h : detection.hypotheses) {
    if (!h.accepted) continue;
    const double diag = std::hypot(h.box.length_m, h.box.width_m);
    int best_id = -1;
    double best = threshold;
    for (const AcceptedVehicle& k : known) {
      // The cheap tests first (reach, then the angle), as in rescue_rejected.
      if (!may_overlap(h.box, diag, k.box, std::hypot(k.box.length_m, k.box.width_m))) continue;
      const double g = angle_similarity(h.box.pose.theta, k.box.pose.theta);
      if (g <= best) continue;
      const double s = std::min(overlap_similarity(h.box, k.box), g);
      if (s > best) {
        best = s;
        best_id = k.id;
      }
    }
    if (best_id >= 0) ids.push_back(best_id);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

void Confirmations::add(std::span<const int> ids) {
  for (int id : ids) {
    if (id < 0) continue;
    if (static_cast<size_t>(id) >= count_.size()) count_.resize(static_cast<size_t>(id) + 1, 0);
    ++count_[static_cast<size_t>(id)];
  }
}

}  // namespace parkmap
