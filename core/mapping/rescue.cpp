#include "core/mapping/rescue.h"

#include <algorithm>

#include "core/mapping/similarity.h"

namespace parkmap {

std::vector<Rescue> rescue_rejected(const Detection& detection,
                                    const std::vector<AcceptedVehicle>& accepted,
                                    double threshold) {
  std::vector<Rescue> candidates;
  const auto& hyps = detection.hypotheses;
  for (size_t h = 0; h < hyps.size(); ++h) {
    if (hyps[h].accepted) continue;
    // A rejected peak on a vehicle this scan already accepted is a duplicate, not a rescue.
    bool duplicate = false;
    for (const auto& other : hyps) {
      if (other.accepted && overlap_similarity(other.box, hyps[h].box) > 0.0) {
        duplicate = true;
        break;
      }
    }
    if (duplicate) continue;
    Rescue best;
    for (const auto& a : accepted) {
      // similarity = min(f, g) (eqs. 2, 3) exceeds a threshold >= 0 only if the cheap angle
      // similarity g does: test it before the polygon clip of f (the same result, profile
      // note 5 of tests/bench/profile.md).
      if (threshold >= 0.0 &&
          angle_similarity(hyps[h].box.pose.theta, a.box.pose.theta) <= threshold) {
        continue;
      }
      const double s = similarity(hyps[h].box, a.box);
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
