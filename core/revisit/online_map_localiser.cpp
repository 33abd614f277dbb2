#include "core/revisit/online_map_localiser.h"

#include <Eigen/LU>

#include "core/geometry/angle.h"
#include "core/scanmatch/scan_matcher.h"
#include "core/slam/motion_model.h"

namespace parkmap {

OnlineMapLocaliser::OnlineMapLocaliser(const Pose2& run_to_saved, const ScanMatchOptions& options,
                                       const SlamOptions& slam,
                                       const MapLocalisationOptions& revisit)
    : options_(options), slam_(slam), revisit_(revisit), start_(run_to_saved) {}

MapTrackingStep OnlineMapLocaliser::step(const Pose2& run_pose, const Pose2& path_pose,
                                         const ScanPoints* points, const SavedMapStructure& saved) {
  MapTrackingStep out;
  // The estimate as a motion from the world origin: compose_motion and fuse_motions then do the
  // EKF's prediction and update in the world frame.
  if (!started_) {
    const double s = revisit_.initial_sigma_m, r = revisit_.initial_sigma_rad;
    state_.estimate = {start_ * run_pose, Eigen::Vector3d(s * s, s * s, r * r).asDiagonal()};
    started_ = true;
  } else {
    const Pose2 u = path_pose_.between(path_pose);
    state_.estimate =
        compose_motion(state_.estimate, {u, odometry_motion_prior(Pose2(), u, slam_).cov});
  }
  state_.run_pose = run_pose;
  path_pose_ = path_pose;
  if (points) {
    ++state_.steps;
    ++state_.steps_since_fix;
    const ScanMatchResult m =
        ScanMatcher(options_).match(*points, state_.estimate.delta, saved.structure);
    state_.last_score = m.score;
    if (m.accepted()) {
      out.matched = true;
      const Eigen::Matrix3d r = match_motion_covariance(m, Pose2(), options_);
      const Pose2 d = state_.estimate.delta.between(m.pose);
      // The innovation in the world frame (the estimate's translation frame), heading wrapped.
      const Eigen::Vector3d v(m.pose.x - state_.estimate.delta.x,
                              m.pose.y - state_.estimate.delta.y, normalize_angle(d.theta));
      const double chi2 = v.dot((state_.estimate.cov + r).inverse() * v);
      if (chi2 <= revisit_.gate_chi2) {
        state_.estimate = fuse_motions(state_.estimate, {m.pose, r});
        out.prior = PosePrior{0, m.pose, r, m.score};
        ++state_.used;
        state_.steps_since_fix = 0;
        score_sum_ += m.score;
        state_.mean_score = score_sum_ / static_cast<double>(state_.used);
      } else {
        ++state_.gated;
      }
    }
  }
  state_.run_to_saved = state_.estimate.delta * run_pose.inverse();
  return out;
}

}  // namespace parkmap
