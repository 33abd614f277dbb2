#pragma once
// The SLAM observation model checked against truth: how large the errors of stage-2 vehicle
// observations really are, next to the stds vehicle_slam_observation() gives them (paper
// section 4 needs the landmarks' uncertainty to be honest for the particles' weights to rank
// the hypotheses; docs/slam.md). Grouped the way the model is: the axis by whether a long side
// was seen (slam.obs_sigma_theta_rad / obs_sigma_theta_end_only_rad), the centre across the
// vehicle's axis (obs_sigma_xy_m + obs_sigma_xy_per_m x range) and along it by what fixed the
// length (obs_sigma_along_measured_m / obs_sigma_along_m / obs_sigma_along_unseen_m, added to
// the isotropic part).
// The errors are those of matched detections only (detection_eval.h: centre within 0.4 m,
// axis within 8 deg), so gross errors are left out: the rms is that of the inliers the filter's
// association gate would accept. Plain computation on values.
#include <array>

#include "core/detection/detection.h"
#include "core/detection/vehicle_model_options.h"
#include "core/geometry/oriented_box.h"
#include "core/slam/slam_options.h"

namespace parkmap {

// One group of errors: count, sum of squared measured errors and of the model's variances.
struct NoiseGroup {
  long n = 0;
  double sum_sq_error = 0.0;     // m^2 or rad^2
  double sum_model_var = 0.0;    // the model's variance for the same observations
  double rms_error() const;      // 0 when empty
  double model_rms_std() const;  // sqrt(mean model variance); 0 when empty
};

enum class NoiseKind {
  kAxisLongSide,   // axis, a long side seen (>= 1.5 m of it)
  kAxisEndOnly,    // axis, no long side seen
  kAcross,         // centre across the vehicle's axis
  kAlongMeasured,  // centre along the axis, short side seen and the length measured
  kAlongModel,     // ... short side seen, the model length assumed
  kAlongUnseen,    // ... no short side seen
};
constexpr int kNoiseKinds = 6;

struct ObservationNoise {
  std::array<NoiseGroup, kNoiseKinds> groups;
  NoiseGroup& operator[](NoiseKind k) { return groups[static_cast<size_t>(k)]; }
  const NoiseGroup& operator[](NoiseKind k) const { return groups[static_cast<size_t>(k)]; }
};

// Short name ("axis_long_side", ...), the parameter the group's model std comes from, and
// whether the group's errors are angles (rad) rather than lengths (m).
const char* to_string(NoiseKind k);
const char* model_parameter(NoiseKind k);
bool is_angle(NoiseKind k);

// Adds the errors of the observation of `h` (a stage-2 hypothesis, sensor frame) against the
// truth vehicle `truth` (the same frame) to `noise`, with the model's variances from `slam`.
// The errors are measured in the truth vehicle's frame (along / across its axis).
void add_observation_error(const VehicleHypothesis& h, const OrientedBox& truth,
                           const SlamOptions& slam, const VehicleModelOptions& vehicle,
                           ObservationNoise& noise);

}  // namespace parkmap
