#pragma once
// What the least-squares refinement (map_refinement.h) keeps of each FastSLAM update step, and
// how steps are recorded: one pose per step, or per keyframe when steps are folded together.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/mapping/mapping_options.h"
#include "core/scanmatch/scan_points.h"
#include "core/slam/motion_estimate.h"
#include "core/slam/slam_options.h"

namespace parkmap {

// One vehicle observation: pose (x, y, theta modulo pi) in the sensor frame and its noise
// covariance (LandmarkObservation's z and noise, vehicle_slam_observation.h), and what fixed its
// centre along the axis: anchor_x = +1 / -1 when the seen short side is the box's +x / -x end
// (of theta as in z; 0: none seen), the box length, and whether it was measured (else the
// model's, the centre half of it behind the seen end).
struct RefinementObservation {
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  Eigen::Matrix3d noise = Eigen::Matrix3d::Identity();
  int anchor_x = 0;
  double length_m = 0.0;
  bool length_measured = false;
};

// `ob.z` re-centred for a vehicle of length `length_m` (issue 20's centre error): a view that
// did not measure the length but saw a short side put the centre half its model length behind
// that end, so the centre moves by anchor_x x (ob.length_m - length_m) / 2 along the axis (the
// formula of core/slam/vehicle_size.h's size_corrected). Unchanged when the view measured the
// length, saw no end, or `length_m` is not positive (the vehicle's length unknown).
inline Eigen::Vector3d recentred(const RefinementObservation& ob, double length_m) {
  if (ob.anchor_x == 0 || ob.length_measured || length_m <= 0.0) return ob.z;
  const double d = ob.anchor_x * 0.5 * (ob.length_m - length_m);
  return {ob.z.x() + std::cos(ob.z.z()) * d, ob.z.y() + std::sin(ob.z.z()) * d, ob.z.z()};
}

// What the refinement keeps of one FastSLAM update step.
struct RefinementStep {
  int64_t scan = 0;  // index of the scan in the log
  // Dead-reckoned pose at this scan (world frame); nullopt: the scan had no odometry.
  std::optional<Pose2> odometry;
  // The odometry ran without a gap from the previous step to this one (both have `odometry`),
  // so their relative motion is odometry.between(odometry).
  bool linked = false;
  Pose2 sensor_in_robot;
  std::vector<RefinementObservation> observations;  // vehicles only, sensor frame
  // Scan matching's measurement of the motion from the previous step to this one (previous
  // step's robot frame) with its covariance (mapping.refine_scan_links); nullopt: no match (the
  // first step, a rejected match, or a previous step whose scan is not in the submap).
  std::optional<MotionEstimate> scan_link;
  // The step's scan as scan matching uses it (robot frame), for loop closure; null when off.
  std::shared_ptr<const ScanPoints> scan_points;
};

// A run's steps. Shared, immutable steps: copying a pipeline (the studio keeps a checkpoint copy
// every 200 scans) copies one pointer per step, not its observations.
using RefinementSteps = std::vector<std::shared_ptr<const RefinementStep>>;

// Appends `step` to `steps`, or folds its observations into the last step (a keyframe) when
// the odometry links the two and the robot moved less than options.refine_keyframe_m (and
// turned less than 20 deg) in between: the observations are moved into the keyframe's sensor
// frame by the odometry's motion and their noise grows by that motion's (motion_model.h). Fewer
// poses make the refinement's solve faster and smaller; 0 m keeps every step. A folded keyframe
// is replaced by a new one (the old may be shared).
void append_refinement_step(RefinementSteps& steps, RefinementStep step, const SlamOptions& slam,
                            const MappingOptions& options);

}  // namespace parkmap
