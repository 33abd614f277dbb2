#include "core/io/victoria_park_odometry.h"

#include <cmath>

namespace parkmap {

Pose2 AckermannOdometry::motion(double dt) const {
  if (dt <= 0.0) return {};
  const double tan_a = std::tan(controls_.steering_rad);
  const double L = model_.wheelbase_m;
  // The encoder is on the left rear wheel, H to the left of the axle centre: it is the inner
  // wheel in a left turn, so the centre moves faster than the encoder reports.
  const double v = controls_.speed_mps / (1.0 - tan_a * model_.encoder_offset_m / L);
  const double w = v * tan_a / L;
  const double dth = w * dt;
  if (std::abs(dth) < 1e-9) return {v * dt, 0.5 * v * dt * dth, dth};
  const double r = v / w;
  return {r * std::sin(dth), r * (1.0 - std::cos(dth)), dth};
}

void AckermannOdometry::add(const DrsSample& sample) {
  if (!started_) {
    started_ = true;
    t_s_ = sample.t_s;
  } else if (sample.t_s > t_s_) {
    pose_ = pose_ * motion(sample.t_s - t_s_);
    t_s_ = sample.t_s;
  }
  controls_ = sample;
}

Odometry AckermannOdometry::at(double t_s) const {
  if (!started_ || t_s <= t_s_) return {t_s, pose_};
  return {t_s, pose_ * motion(t_s - t_s_)};
}

}  // namespace parkmap
