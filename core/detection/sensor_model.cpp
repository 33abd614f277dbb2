#include "core/detection/sensor_model.h"

#include <algorithm>
#include <cmath>

namespace parkmap {

double side_prior(SideKind kind, const VehicleModelOptions& vehicle, bool printed_formula) {
  const double L = vehicle.length_m, l = vehicle.width_m;
  const bool width = kind == SideKind::kWidth;
  if (printed_formula) return width ? L / (l + L) : l / (l + L);
  return width ? l / (l + L) : L / (l + L);
}

SideMismatch side_mismatch(const Segment& s, const Pose2& pose, SideKind kind,
                           const VehicleModelOptions& vehicle) {
  const double hl = 0.5 * vehicle.length_m, hw = 0.5 * vehicle.width_m;
  const Eigen::Vector2d o = pose.inverse_transform({0.0, 0.0});  // sensor in the vehicle frame
  const Eigen::Vector2d qa = pose.inverse_transform(s.a), qb = pose.inverse_transform(s.b);
  // In the vehicle frame the length sides are y = +-l/2 (x in [-L/2, L/2]) and the width sides
  // x = +-L/2; "along" is the coordinate along the side, "across" the one normal to it.
  const bool length = kind == SideKind::kLength;
  const double o_across = length ? o.y() : o.x();
  const double half_side = length ? hl : hw;    // half extent along the side
  const double half_offset = length ? hw : hl;  // distance of the side from the centre
  SideMismatch m;
  m.visible = std::abs(o_across) > half_offset;
  if (!m.visible) return m;
  const double side_at = o_across > 0.0 ? half_offset : -half_offset;
  for (const Eigen::Vector2d* q : {&qa, &qb}) {
    const double along = length ? q->x() : q->y(), across = length ? q->y() : q->x();
    const double over = std::max(0.0, std::abs(along) - half_side);
    const double off = across - side_at;
    m.overhang_sq += 0.5 * over * over;
    m.offset_sq += 0.5 * off * off;
  }
  return m;
}

double side_angle_diff(double segment_angle_rad, double pose_theta_rad, SideKind kind) {
  const double side_dir = kind == SideKind::kLength ? pose_theta_rad : pose_theta_rad + 0.5 * kPi;
  return axis_diff(segment_angle_rad, side_dir);
}

double side_angle_diff(const Segment& s, double pose_theta_rad, SideKind kind) {
  return side_angle_diff(s.angle(), pose_theta_rad, kind);
}

double pseudo_gaussian(const Segment& s, const Pose2& pose, SideKind kind,
                       const VehicleModelOptions& vehicle, const HistogramOptions& options) {
  const SideMismatch m = side_mismatch(s, pose, kind, vehicle);
  if (!m.visible) return 0.0;
  const double da = side_angle_diff(s, pose.theta, kind);
  const double sd = options.sigma_distance_m, so = options.sigma_overhang_m;
  const double sa = options.sigma_angle_rad;
  return std::exp(-m.offset_sq / (2.0 * sd * sd) - m.overhang_sq / (2.0 * so * so) -
                  da * da / (2.0 * sa * sa));
}

double segment_compatibility(const Segment& s, const Pose2& pose,
                             const VehicleModelOptions& vehicle, const HistogramOptions& options) {
  double p = 0.0;
  for (SideKind kind : {SideKind::kWidth, SideKind::kLength}) {
    p += side_prior(kind, vehicle, options.prior_printed_formula) *
         pseudo_gaussian(s, pose, kind, vehicle, options);
  }
  return p;
}

double log_factor(const Segment& s, const Pose2& pose, const VehicleModelOptions& vehicle,
                  const HistogramOptions& options) {
  const double eps = options.negligible_probability;
  return std::log(std::max(segment_compatibility(s, pose, vehicle, options), eps) / eps);
}

}  // namespace parkmap
