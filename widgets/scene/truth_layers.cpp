#include "widgets/scene/truth_layers.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "widgets/palette.h"
#include "widgets/scene/detection_layers.h"

namespace parkmap {

void add_dashed_box(PolyBuilder& out, const OrientedBox& box, const QColor& color, double dash_m,
                    double z) {
  const auto c = box.corners();
  for (size_t k = 0; k < c.size(); ++k) {
    const Eigen::Vector2d a = c[k], b = c[(k + 1) % c.size()];
    const double len = (b - a).norm();
    if (!(len > 0.0)) continue;
    const Eigen::Vector2d dir = (b - a) / len;
    // Counted, not accumulated: a sum of 0.6 m steps falls short of 1.8 m by a rounding error
    // and would add a dash of nothing at the corner.
    for (int k = 0; 2.0 * dash_m * k < len - 1e-9; ++k) {
      const double s = 2.0 * dash_m * k;
      out.add_line(a + s * dir, a + std::min(s + dash_m, len) * dir, color, z);
    }
  }
}

void add_error_path(PolyBuilder& out, const std::vector<Eigen::Vector2d>& points,
                    const std::vector<double>& error_m, double full_scale_m, double z) {
  const size_t n = std::min(points.size(), error_m.size());
  for (size_t i = 1; i < n; ++i) {
    if (error_m[i] < 0.0) continue;
    const double u = std::clamp(error_m[i] / full_scale_m, 0.0, 1.0);
    out.add_line(points[i - 1], points[i], palette::heat(u), z);
  }
}

void add_truth_scores(PolyBuilder& out, const Detection& d,
                      const std::vector<OrientedBox>& truth_vehicles, const DetectionErrors& errors,
                      const Pose2& sensor_world, double z) {
  for (const auto& match : errors.matched) {
    out.add_box(to_world(d.hypotheses[static_cast<size_t>(match.first)].box, sensor_world),
                palette::truth_matched(), z);
  }
  for (const int h : errors.false_accepted) {
    const OrientedBox box = to_world(d.hypotheses[static_cast<size_t>(h)].box, sensor_world);
    out.add_box(box, palette::truth_false(), z);
    const auto c = box.corners();
    out.add_line(c[0], c[2], palette::truth_false(), z);
    out.add_line(c[1], c[3], palette::truth_false(), z);
  }
  for (const int v : errors.missed) {
    add_dashed_box(out, to_world(truth_vehicles[static_cast<size_t>(v)], sensor_world),
                   palette::truth_missed(), 0.3, z);
  }
}

}  // namespace parkmap
