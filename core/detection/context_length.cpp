#include "core/detection/context_length.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace parkmap {
Facing facing(const OrientedBox& box) {
  const Eigen::Vector2d s = box.pose.inverse_transform(Eigen::Vector2d::Zero());
  const auto sign_beyond = [](double v, double half) { return v > half ? 1 : v < -half ? -1 : 0; };
  return {sign_beyond(s.x(), 0.5 * box.length_m), sign_beyond(s.y(), 0.5 * box.width_m)};
}

OrientedBox with_length_from_seen_end(const OrientedBox& box, double length_m) {
  // The centre moves half the change away from the sensor.
  const double shift = -0.5 * (length_m - box.length_m) * facing(box).end;
  const Eigen::Vector2d c = PoseFrame(box.pose).transform({shift, 0.0});
  return {Pose2(c.x(), c.y(), box.pose.theta), length_m, box.width_m};
}

double context_side_length_m(const OrientedBox& box, const ContextPoints& context,
                             const StructureOptions& options) {
  const Facing f = facing(box);
  if (f.end == 0 || f.side == 0 || context.empty()) return 0.0;
  const PoseFrame frame(box.pose);
  const double end_x = 0.5 * box.length_m * f.end, side_y = 0.5 * box.width_m * f.side;
  // The long side's line in the sensor frame: through the seen corner along the axis.
  const Eigen::Vector2d corner = frame.transform({end_x, side_y});
  const Eigen::Vector2d axis(frame.c, frame.s);
  std::vector<double> along;  // distances from the seen end into the vehicle
  context.for_each_near_line(corner, axis, options.context_line_tolerance_m,
                             [&](const Eigen::Vector2d& p) {
                               const Eigen::Vector2d q = frame.inverse_transform(p);
                               if (std::abs(q.y() - side_y) > options.context_line_tolerance_m)
                                 return;
                               const double t = -f.end * (q.x() - end_x);
                               if (t >= 0.0) along.push_back(t);
                             });
  return chain_reach(along, options.context_length_gap_m);
}

bool lengthen_from_context(VehicleHypothesis& h, const ContextPoints& context,
                           const GatingOptions& gating, const StructureOptions& options) {
  if (options.context_length_gap_m <= 0.0 || !h.accepted || h.length_to_end) return false;
  const double seen = context_side_length_m(h.box, context, options);
  const double length =
      std::min(seen + gating.corner_allowance_m, std::max(gating.max_measured_length_m, 0.0));
  if (length <= h.box.length_m) return false;
  h.box = with_length_from_seen_end(h.box, length);
  return true;
}

}  // namespace parkmap
