#include "core/detection/inside_seen.h"

#include <cmath>

namespace parkmap {

int points_inside(const OrientedBox& box, const std::vector<Eigen::Vector2d>& context,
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
  for (const auto& p : context) {
    const Eigen::Vector2d l = frame.inverse_transform(p);
    n += l.x() > x_lo && l.x() < x_hi && l.y() > y_lo && l.y() < y_hi;
  }
  return n;
}

void reject_inside_seen(Detection& d, const std::vector<Eigen::Vector2d>& context,
                        const StructureOptions& options) {
  if (options.max_points_inside < 0) return;
  for (auto& h : d.hypotheses) {
    if (!h.accepted) continue;
    h.points_inside = points_inside(h.box, context, options);
    if (h.points_inside > options.max_points_inside) {
      h.accepted = false;
      h.reason = RejectReason::kInsideSeen;
    }
  }
}

}  // namespace parkmap
