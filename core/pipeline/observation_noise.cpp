#include "core/pipeline/observation_noise.h"

#include <cmath>

#include "core/geometry/angle.h"
#include "core/pipeline/vehicle_slam_observation.h"

namespace parkmap {
namespace {

struct KindInfo {
  const char* name;
  const char* parameter;
  bool angle;
};

// Indexed by NoiseKind.
constexpr std::array<KindInfo, kNoiseKinds> kKinds{{
    {"axis_long_side", "slam.obs_sigma_theta_rad", true},
    {"axis_end_only", "slam.obs_sigma_theta_end_only_rad", true},
    {"across", "slam.obs_sigma_xy_m + obs_sigma_xy_per_m x range", false},
    {"along_length_measured", "slam.obs_sigma_along_measured_m (+ across)", false},
    {"along_model_length", "slam.obs_sigma_along_m (+ across)", false},
    {"along_no_short_side", "slam.obs_sigma_along_unseen_m (+ across)", false},
}};

const KindInfo& info(NoiseKind k) { return kKinds[static_cast<size_t>(k)]; }

void add(NoiseGroup& g, double error, double model_var) {
  ++g.n;
  g.sum_sq_error += error * error;
  g.sum_model_var += model_var;
}

NoiseKind along_kind(AlongFix fix) {
  switch (fix) {
    case AlongFix::kLengthMeasured:
      return NoiseKind::kAlongMeasured;
    case AlongFix::kModelLength:
      return NoiseKind::kAlongModel;
    case AlongFix::kNoShortSide:
      break;
  }
  return NoiseKind::kAlongUnseen;
}

}  // namespace

double NoiseGroup::rms_error() const { return n ? std::sqrt(sum_sq_error / double(n)) : 0.0; }
double NoiseGroup::model_rms_std() const { return n ? std::sqrt(sum_model_var / double(n)) : 0.0; }

const char* to_string(NoiseKind k) { return info(k).name; }
const char* model_parameter(NoiseKind k) { return info(k).parameter; }
bool is_angle(NoiseKind k) { return info(k).angle; }

void add_observation_error(const VehicleHypothesis& h, const OrientedBox& truth,
                           const SlamOptions& slam, const VehicleModelOptions& vehicle,
                           ObservationNoise& noise) {
  // The same classification and noise as the filter gets (scale 1: not a rescued hypothesis).
  const LandmarkObservation ob = vehicle_slam_observation(h, 0, 1.0, slam, vehicle);
  const ObservationView view = observation_view(visible_sides(h, vehicle));

  const double axis_error = axis_diff(ob.z.z(), truth.pose.theta);
  add(noise[view.long_side ? NoiseKind::kAxisLongSide : NoiseKind::kAxisEndOnly], axis_error,
      ob.noise(2, 2));

  // Centre error in the truth vehicle's frame, and the model's variance in the same directions.
  const Eigen::Matrix2d r = truth.pose.rotation();
  const Eigen::Vector2d e = r.transpose() * (ob.z.head<2>() - truth.pose.translation());
  const Eigen::Matrix2d cov = r.transpose() * ob.noise.topLeftCorner<2, 2>() * r;
  add(noise[NoiseKind::kAcross], e.y(), cov(1, 1));
  add(noise[along_kind(view.along)], e.x(), cov(0, 0));
}

}  // namespace parkmap
