#include "widgets/scene/detection_layers.h"

#include <cstdio>
#include <limits>

#include "widgets/palette.h"

namespace parkmap {

OrientedBox to_world(const OrientedBox& box, const Pose2& sensor_world) {
  return {sensor_world * box.pose, box.length_m, box.width_m};
}

void add_segments(PolyBuilder& out, const Detection& d, const Pose2& sensor_world, double z) {
  for (const Segment& s : d.segments) {
    out.add_line(sensor_world.transform(s.a), sensor_world.transform(s.b), palette::segments(), z);
  }
}

void add_hypotheses(PolyBuilder& out, const Detection& d, const Pose2& sensor_world, double z) {
  const QColor c = palette::hypothesis_stage1();
  for (const VehicleHypothesis& h : d.hypotheses) {
    const OrientedBox b = to_world(h.box, sensor_world);
    out.add_box(b, c, z);
    out.add_line(b.pose.translation(), b.pose.transform({0.25 * b.length_m, 0.0}), c, z);
  }
}

void add_gating_boxes(PolyBuilder& out, const Detection& d, const Pose2& sensor_world,
                      bool accepted, double z) {
  const QColor c = accepted ? palette::accepted_box() : palette::rejected_box();
  for (const VehicleHypothesis& h : d.hypotheses) {
    if (h.accepted != accepted) continue;
    out.add_box(to_world(h.box, sensor_world), c, z);
    out.add_box(to_world(h.inner_box, sensor_world), c, z);
    out.add_box(to_world(h.outer_box, sensor_world), c, z);
  }
}

std::optional<int> hypothesis_at(const Detection& d, const Pose2& sensor_world,
                                 const Eigen::Vector2d& p) {
  const Eigen::Vector2d local = sensor_world.inverse_transform(p);
  std::optional<int> best;
  double best_area = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < d.hypotheses.size(); ++i) {
    const OrientedBox& outer = d.hypotheses[i].outer_box;
    const OrientedBox& box = outer.area() > 0.0 ? outer : d.hypotheses[i].box;
    if (box.contains(local) && box.area() < best_area) {
      best_area = box.area();
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::string describe_hypothesis(const VehicleHypothesis& h) {
  char buf[256];
  if (h.accepted) {
    std::snprintf(buf, sizeof buf, "accepted, support %.2f, score %.2f", h.support, h.score);
  } else {
    std::snprintf(buf, sizeof buf, "rejected: %s, support %.2f, score %.2f", to_string(h.reason),
                  h.support, h.score);
  }
  return buf;
}

}  // namespace parkmap
