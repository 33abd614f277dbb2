#include "core/detection/attached_structure.h"

#include <algorithm>

#include "core/detection/side_continuation.h"

namespace parkmap {
namespace {

// The mean distance (m) between the returns of `s`, one beam to the next.
double beam_spacing_m(const Segment& s) {
  return s.length() / std::max(1, s.last_beam - s.first_beam);
}

}  // namespace

Attachment attachment(const VehicleHypothesis& h, const std::vector<Segment>& segments,
                      const StructureOptions& options) {
  constexpr int kMaxBeams = 2;  // a dropout or two at the junction
  Attachment longest;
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
      const double tolerance =
          options.attach_gap_m +
          options.attach_spacing_ratio * std::max(beam_spacing_m(s), beam_spacing_m(t));
      if (gap <= tolerance && t.length() > longest.length_m)
        longest = {static_cast<int>(k), t.length()};
    }
  }
  return longest;
}

void reject_attached(VehicleHypothesis& h, const StructureOptions& options) {
  if (options.attach_min_length_m <= 0.0 || h.attached_m < options.attach_min_length_m) return;
  h.accepted = false;
  h.reason = RejectReason::kAttached;
}

double attached_in_context_m(const Segment& s, const ContextPoints& context, const OrientedBox& box,
                             const StructureOptions& options) {
  // The attached surface starts at the box's edge and leads away from it: its reach beyond the
  // box is its length and what the recent scans add to it.
  return std::max(s.length(), context_continuation_m(s, context, box, options));
}

}  // namespace parkmap
