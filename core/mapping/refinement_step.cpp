#include "core/mapping/refinement_step.h"

#include <cmath>

#include "core/geometry/angle.h"
#include "core/slam/motion_model.h"

namespace parkmap {

void append_refinement_step(RefinementSteps& steps, RefinementStep step, const SlamOptions& slam,
                            const MappingOptions& options) {
  constexpr double kMaxTurn = 0.35;  // rad
  const bool foldable = options.refine_keyframe_m > 0.0 && !steps.empty() && step.linked &&
                        step.odometry && steps.back()->odometry;
  const Pose2 motion = foldable ? steps.back()->odometry->between(*step.odometry) : Pose2();
  if (!foldable || std::hypot(motion.x, motion.y) >= options.refine_keyframe_m ||
      std::abs(motion.theta) >= kMaxTurn) {
    steps.push_back(std::make_shared<const RefinementStep>(std::move(step)));
    return;
  }
  auto keyframe = std::make_shared<RefinementStep>(*steps.back());
  // In the keyframe's sensor frame: S^-1 * motion * S * z.
  const Pose2& sensor = step.sensor_in_robot;
  const Pose2 to_keyframe = sensor.inverse() * motion * sensor;
  const Eigen::Matrix3d motion_cov = odometry_motion_prior(Pose2(), motion, slam).cov;
  const Eigen::Matrix2d r = to_keyframe.rotation();
  for (RefinementObservation& ob : step.observations) {
    const Pose2 z = to_keyframe * Pose2(ob.z.x(), ob.z.y(), ob.z.z());
    Eigen::Matrix3d noise = Eigen::Matrix3d::Zero();
    noise.topLeftCorner<2, 2>() = r * ob.noise.topLeftCorner<2, 2>() * r.transpose();
    noise(2, 2) = ob.noise(2, 2);
    // The motion's own uncertainty: its translation, and its heading error swung out to the
    // vehicle's range.
    const double range2 = z.translation().squaredNorm();
    noise.topLeftCorner<2, 2>() +=
        motion_cov.topLeftCorner<2, 2>() + motion_cov(2, 2) * range2 * Eigen::Matrix2d::Identity();
    noise(2, 2) += motion_cov(2, 2);
    // The axis is kept modulo pi: where normalising turns it by pi, the seen end is the other.
    const double axis = normalize_axis(z.theta);
    const bool turned = std::abs(std::remainder(z.theta - axis, 2.0 * kPi)) > 0.5 * kPi;
    keyframe->observations.push_back({Eigen::Vector3d(z.x, z.y, axis), noise,
                                      turned ? -ob.anchor_x : ob.anchor_x, ob.length_m,
                                      ob.length_measured});
  }
  steps.back() = std::move(keyframe);
}

}  // namespace parkmap
