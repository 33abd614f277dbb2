#include "core/revisit/map_localisation.h"

#include <Eigen/LU>

#include "core/geometry/angle.h"
#include "core/scanmatch/scan_matcher.h"
#include "core/slam/motion_estimate.h"
#include "core/slam/motion_model.h"

namespace parkmap {

MapLocalisation localise_steps(const RefinementSteps& steps, const std::vector<Pose2>& path,
                               const SavedMapStructure& saved, const ScanMatchOptions& options,
                               const SlamOptions& slam, const MapLocalisationOptions& revisit) {
  MapLocalisation out;
  if (steps.empty() || steps.size() != path.size()) return out;
  const ScanMatcher matcher(options);
  double score_sum = 0.0;
  // The estimate as a motion from the world origin: compose_motion and fuse_motions then do the
  // EKF's prediction and update in the world frame.
  MotionEstimate estimate{path[0],
                          Eigen::Vector3d(revisit.initial_sigma_m * revisit.initial_sigma_m,
                                          revisit.initial_sigma_m * revisit.initial_sigma_m,
                                          revisit.initial_sigma_rad * revisit.initial_sigma_rad)
                              .asDiagonal()};
  for (size_t i = 0; i < steps.size(); ++i) {
    if (i > 0) {
      const Pose2 u = path[i - 1].between(path[i]);
      estimate = compose_motion(estimate, {u, odometry_motion_prior(Pose2(), u, slam).cov});
    }
    if (const auto& points = steps[i]->scan_points) {
      ++out.steps;
      const ScanMatchResult m = matcher.match(*points, estimate.delta, saved.structure);
      if (m.accepted()) {
        const Eigen::Matrix3d r = match_motion_covariance(m, Pose2(), options);
        const Pose2 d = estimate.delta.between(m.pose);
        // The innovation in the world frame (the estimate's translation frame), heading wrapped.
        const Eigen::Vector3d v(m.pose.x - estimate.delta.x, m.pose.y - estimate.delta.y,
                                normalize_angle(d.theta));
        const double chi2 = v.dot((estimate.cov + r).inverse() * v);
        if (chi2 <= revisit.gate_chi2) {
          estimate = fuse_motions(estimate, {m.pose, r});
          out.priors.push_back({static_cast<int>(i), m.pose, r, m.score});
          score_sum += m.score;
        } else {
          ++out.gated;
        }
      }
    }
  }
  if (!out.priors.empty()) out.mean_score = score_sum / static_cast<double>(out.priors.size());
  return out;
}

}  // namespace parkmap
