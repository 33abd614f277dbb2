#include "core/detection/inside_seen.h"

#include <algorithm>
#include <cmath>

#include "core/detection/attached_structure.h"
#include "core/detection/side_continuation.h"

namespace parkmap {

int points_inside(const OrientedBox& box, const std::vector<Eigen::Vector2d>& context,
                  const StructureOptions& options) {
  return points_inside(box, ContextPoints(context), options);
}

int points_inside(const OrientedBox& box, const ContextPoints& context,
                  const StructureOptions& options) {
  // Box frame: the sides facing the sensor are those whose outward normal points to it.
  const Eigen::Vector2d sensor = box.pose.inverse_transform(Eigen::Vector2d::Zero());
  const double hl = 0.5 * box.length_m, hw = 0.5 * box.width_m;
  constexpr double kBehindSurface_m = 0.15;  // range noise and the rounded corners
  // [lo, hi] along each axis: 0.15 m behind the near face to `m` before the far one.
  auto range = [&](double half, double sensor_coord, double m) {
    return sensor_coord >= 0.0 ? std::pair{-half + m, half - kBehindSurface_m}
                               : std::pair{-half + kBehindSurface_m, half - m};
  };
  const auto [x_lo, x_hi] = range(hl, sensor.x(), options.inside_margin_length_m);
  const auto [y_lo, y_hi] = range(hw, sensor.y(), options.inside_margin_width_m);
  if (x_lo >= x_hi || y_lo >= y_hi) return 0;
  int n = 0;
  const PoseFrame frame(box.pose);
  // Only points in the box's bounding rectangle can be in its inner part.
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const Eigen::Vector2d& c : box.corners()) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  context.for_each_in_rect(lo, hi, [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d l = frame.inverse_transform(p);
    n += l.x() > x_lo && l.x() < x_hi && l.y() > y_lo && l.y() < y_hi;
  });
  return n;
}

void reject_by_context(Detection& d, const std::vector<Eigen::Vector2d>& context,
                       double outer_ratio, const StructureOptions& options) {
  // Indexed once for every box and side of this scan's hypotheses.
  reject_by_context(d, ContextPoints(context), outer_ratio, options);
}

void reject_by_context(Detection& d, const ContextPoints& indexed, double outer_ratio,
                       const StructureOptions& options) {
  for (auto& h : d.hypotheses) {
    if (!h.accepted) continue;
    if (options.max_points_inside >= 0) {
      h.points_inside = points_inside(h.box, indexed, options);
      if (h.points_inside > options.max_points_inside) {
        h.accepted = false;
        h.reason = RejectReason::kInsideSeen;
        continue;
      }
    }
    const OrientedBox outer = h.box.scaled(outer_ratio);
    reject_continued_sides(h, d.segments, options, [&](const Segment& s) {
      return context_continuation_m(s, indexed, outer, options);
    });
    if (h.accepted && h.attached_segment >= 0 && options.attach_min_length_m > 0.0) {
      h.attached_m = std::max(
          h.attached_m, attached_in_context_m(d.segments[static_cast<size_t>(h.attached_segment)],
                                              indexed, h.box, options));
      reject_attached(h, options);
    }
  }
}

}  // namespace parkmap
