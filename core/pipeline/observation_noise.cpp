#include "core/pipeline/observation_noise.h"

#include <cmath>

#include "core/geometry/angle.h"
#include "core/pipeline/vehicle_slam_observation.h"

namespace parkmap {
namespace {

void add(NoiseGroup& g, double error, double model_var) {
  ++g.n;
  g.sum_sq_error += error * error;
  g.sum_model_var += model_var;
}

}  // namespace

double NoiseGroup::rms_error() const { return n ? std::sqrt(sum_sq_error / double(n)) : 0.0; }
double NoiseGroup::model_rms_std() const { return n ? std::sqrt(sum_model_var / double(n)) : 0.0; }

const char* to_string(NoiseKind k) {
  switch (k) {
    case NoiseKind::kAxisLongSide:
      return "axis_long_side";
    case NoiseKind::kAxisEndOnly:
      return "axis_end_only";
    case NoiseKind::kAcross:
      return "across";
    case NoiseKind::kAlongMeasured:
      return "along_length_measured";
    case NoiseKind::kAlongModel:
      return "along_model_length";
    case NoiseKind::kAlongUnseen:
      return "along_no_short_side";
  }
  return "?";
}

const char* model_parameter(NoiseKind k) {
  switch (k) {
    case NoiseKind::kAxisLongSide:
      return "slam.obs_sigma_theta_rad";
    case NoiseKind::kAxisEndOnly:
      return "slam.obs_sigma_theta_end_only_rad";
    case NoiseKind::kAcross:
      return "slam.obs_sigma_xy_m + obs_sigma_xy_per_m x range";
    case NoiseKind::kAlongMeasured:
      return "slam.obs_sigma_along_measured_m (+ across)";
    case NoiseKind::kAlongModel:
      return "slam.obs_sigma_along_m (+ across)";
    case NoiseKind::kAlongUnseen:
      return "slam.obs_sigma_along_unseen_m (+ across)";
  }
  return "?";
}

void add_observation_error(const VehicleHypothesis& h, const OrientedBox& truth,
                           const SlamOptions& slam, const VehicleModelOptions& vehicle,
                           ObservationNoise& noise) {
  // The same classification and noise as the filter gets (scale 1: not a rescued hypothesis).
  const LandmarkObservation ob = vehicle_slam_observation(h, 0, 1.0, slam, vehicle);
  const VisibleSides seen = visible_sides(h, vehicle);
  const bool long_side = seen.long_side_m >= kMinLongSideSeenM;
  const bool short_side = seen.short_side_m >= kMinShortSideSeenM;

  const double axis_error = axis_diff(ob.z.z(), truth.pose.theta);
  add(noise[long_side ? NoiseKind::kAxisLongSide : NoiseKind::kAxisEndOnly], axis_error,
      ob.noise(2, 2));

  // Centre error in the truth vehicle's frame, and the model's variance in the same directions.
  const Eigen::Matrix2d r = truth.pose.rotation();
  const Eigen::Vector2d e = r.transpose() * (ob.z.head<2>() - truth.pose.translation());
  const Eigen::Matrix2d cov = r.transpose() * ob.noise.topLeftCorner<2, 2>() * r;
  add(noise[NoiseKind::kAcross], e.y(), cov(1, 1));
  const NoiseKind along = !short_side            ? NoiseKind::kAlongUnseen
                          : seen.length_measured ? NoiseKind::kAlongMeasured
                                                 : NoiseKind::kAlongModel;
  add(noise[along], e.x(), cov(0, 0));
}

}  // namespace parkmap
