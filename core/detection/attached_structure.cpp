#include "core/detection/attached_structure.h"

#include <algorithm>
#include <cmath>

#include "core/detection/side_continuation.h"
#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"

namespace parkmap {
namespace {

// The mean distance (m) between the returns of `s`, one beam to the next.
double beam_spacing_m(const Segment& s) {
  return s.length() / std::max(1, s.last_beam - s.first_beam);
}

// Whether `t`, continuing one of `box`'s sides at `junction`, runs along the box's far long
// side: a vehicle's far side is never seen, so a surface there, joined to the seen short end's
// far corner without a gap, backs the box. A parked car has a gap all round (its corners are
// rounded, and the gap to a wall or a neighbour is wider than attach_gap_m).
bool along_far_side(const Segment& t, const Eigen::Vector2d& junction, const OrientedBox& box) {
  constexpr double kMaxTurn_rad = 15.0 * kPi / 180.0;
  constexpr double kFarSideRatio = 0.75;  // of the box's width (measured, or clamped unseen)
  const PoseFrame frame(box.pose);
  const Eigen::Vector2d a = frame.inverse_transform(t.a), b = frame.inverse_transform(t.b);
  const Eigen::Vector2d d = b - a;
  if (std::abs(d.y()) > std::tan(kMaxTurn_rad) * std::abs(d.x())) return false;
  const double towards_sensor = frame.inverse_transform(Eigen::Vector2d::Zero()).y() > 0 ? 1 : -1;
  const double near_side = towards_sensor * 0.5 * box.width_m;
  const double behind = towards_sensor * (near_side - frame.inverse_transform(junction).y());
  return behind >= kFarSideRatio * box.width_m;
}

}  // namespace

double attach_length_threshold_m(bool behind, const StructureOptions& options) {
  if (options.attach_min_length_m <= 0.0) return 0.0;
  return behind && options.attach_behind_min_length_m > 0.0 ? options.attach_behind_min_length_m
                                                            : options.attach_min_length_m;
}

Attachment attachment(const VehicleHypothesis& h, const std::vector<Segment>& segments,
                      const StructureOptions& options) {
  constexpr int kMaxBeams = 2;  // a dropout or two at the junction
  Attachment best;
  if (attach_length_threshold_m(false, options) <= 0.0) return best;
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
      if (gap > tolerance) continue;
      const Attachment a{static_cast<int>(k), t.length(),
                         along_far_side(t, after ? t.a : t.b, h.box)};
      // Against its own threshold: a short surface behind the box outweighs a longer one
      // elsewhere that is still below attach_min_length_m.
      if (best.segment < 0 || a.length_m / attach_length_threshold_m(a.behind, options) >
                                  best.length_m / attach_length_threshold_m(best.behind, options))
        best = a;
    }
  }
  return best;
}

void reject_attached(VehicleHypothesis& h, const StructureOptions& options) {
  const double threshold = attach_length_threshold_m(h.attached_behind, options);
  if (threshold <= 0.0 || h.attached_m < threshold) return;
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
