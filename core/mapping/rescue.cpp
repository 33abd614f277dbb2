#include "core/mapping/rescue.h"

#include <algorithm>
#include <cmath>

#include "core/mapping/similarity.h"

namespace parkmap {

std::vector<Rescue> rescue_rejected(const Detection& detection,
                                    const std::vector<AcceptedVehicle>& accepted,
                                    double threshold) {
  std::vector<Rescue> candidates;
  const auto& hyps = detection.hypotheses;
  // Each box's diagonal once, for the cheap overlap rejection (may_overlap) of every pair below.
  std::vector<double> accepted_diag(accepted.size());
  for (size_t a = 0; a < accepted.size(); ++a) {
    accepted_diag[a] = std::hypot(accepted[a].box.length_m, accepted[a].box.width_m);
  }
  std::vector<size_t> accepted_here;  // the hypotheses this scan accepted
  for (size_t h = 0; h < hyps.size(); ++h) {
    if (hyps[h].accepted) accepted_here.push_back(h);
  }
  for (size_t h = 0; h < hyps.size(); ++h) {
    if (hyps[h].accepted) continue;
    const OrientedBox& box = hyps[h].box;
    const double diag = std::hypot(box.length_m, box.width_m);
    // A rejected peak on a vehicle this scan already accepted is a duplicate, not a rescue.
    const bool duplicate = std::any_of(accepted_here.begin(), accepted_here.end(), [&](size_t o) {
      return overlap_similarity(hyps[o].box, box) > 0.0;
    });
    if (duplicate) continue;
    Rescue best;
    for (size_t k = 0; k < accepted.size(); ++k) {
      const AcceptedVehicle& a = accepted[k];
      double s = 0.0;
      if (threshold >= 0.0) {
        // similarity = min(f, g) (eqs. 2, 3) exceeds a threshold >= 0 only if both f and g do:
        // f > 0 needs the boxes within reach (no libm call), then the angle similarity g (one
        // sin), and only then the polygon clip of f. The same value as similarity(), in the
        // order of cost (profile note 5 and the session 6 section of tests/bench/profile.md).
        if (!may_overlap(box, diag, a.box, accepted_diag[k])) continue;
        const double g = angle_similarity(box.pose.theta, a.box.pose.theta);
        if (g <= threshold) continue;
        s = std::min(overlap_similarity(box, a.box), g);
      } else {
        s = similarity(box, a.box);
      }
      if (s > threshold && s > best.similarity) best = {static_cast<int>(h), a.id, s};
    }
    if (best.id >= 0) candidates.push_back(best);
  }
  // One rescue per accepted vehicle: the most similar hypothesis.
  std::sort(candidates.begin(), candidates.end(), [](const Rescue& a, const Rescue& b) {
    return a.similarity > b.similarity ||
           (a.similarity == b.similarity && a.hypothesis < b.hypothesis);
  });
  std::vector<Rescue> out;
  for (const Rescue& r : candidates) {
    const bool taken =
        std::any_of(out.begin(), out.end(), [&](const Rescue& o) { return o.id == r.id; });
    if (!taken) out.push_back(r);
  }
  std::sort(out.begin(), out.end(),
            [](const Rescue& a, const Rescue& b) { return a.hypothesis < b.hypothesis; });
  return out;
}

}  // namespace parkmap
