#include "core/detection/attached_structure.h"

#include <algorithm>

namespace parkmap {

double attached_length_m(const VehicleHypothesis& h, const std::vector<Segment>& segments,
                         const StructureOptions& options) {
  constexpr int kMaxBeams = 2;  // a dropout or two at the junction
  double longest = 0.0;
  for (int idx : h.filtered_segments) {
    const Segment& s = segments[static_cast<size_t>(idx)];
    for (size_t k = 0; k < segments.size(); ++k) {
      const Segment& t = segments[k];
      if (std::find(h.filtered_segments.begin(), h.filtered_segments.end(), static_cast<int>(k)) !=
          h.filtered_segments.end())
        continue;
      // t follows s (its first beam just after s's last) or precedes it.
      const bool after = t.first_beam >= s.last_beam && t.first_beam <= s.last_beam + kMaxBeams;
      const bool before = t.last_beam <= s.first_beam && t.last_beam >= s.first_beam - kMaxBeams;
      if (!after && !before) continue;
      const double gap = after ? (t.a - s.b).norm() : (t.b - s.a).norm();
      if (gap <= options.attach_gap_m) longest = std::max(longest, t.length());
    }
  }
  return longest;
}

}  // namespace parkmap
