#pragma once
// FastSLAM with vehicles as landmarks (paper, sections 2 and 4; Montemerlo et al. [5, 6]):
// particles over the robot path, each with one small EKF per landmark. A scan step is
//   1. predict: the motion prior of every particle (odometry model, or a random walk when
//      there is no odometry);
//   2. update (particle_update.h): per particle, maximum-likelihood data association of every
//      observation with a Mahalanobis gate; the pose sampled per particle, from the motion
//      model (FastSLAM 1.0) or from the prior sharpened by the associated observations
//      (FastSLAM 2.0, option improved_proposal); EKF updates of the matched landmarks, new
//      landmarks for the rest, the observation likelihoods multiplied into the weight (log
//      domain);
//   3. evidence: once per evidence_step of travel, landmarks expected in view but not observed
//      lose log-odds and are removed below remove_log_odds;
//   4. resample (low variance) when Neff < resample_neff_fraction * N.
// Landmark maps are persistent trees shared between particles (persistent_map.h), so a step
// costs O(N * observations * log landmarks). World frame: the robot pose at the first scan.
// Deterministic for a seed. Not thread-safe; the particles it returns may be kept and read on
// any thread (they are values sharing immutable nodes).
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/landmark/landmark_kind.h"
#include "core/landmark/observation.h"
#include "core/scan/laser_scan.h"
#include "core/slam/landmark.h"
#include "core/slam/motion_estimate.h"
#include "core/slam/motion_model.h"
#include "core/slam/particle.h"
#include "core/slam/slam_options.h"

namespace parkmap {

// What one update did (counts summed over particles, except where named).
struct SlamUpdate {
  int associated = 0;      // observations matched to an existing landmark
  int created = 0;         // landmarks started
  int removed = 0;         // landmarks removed by negative evidence
  int evidence_steps = 0;  // 1 when this update counted evidence
  double neff = 0.0;       // effective sample size before any resampling
  bool resampled = false;
  std::vector<int> best_association;  // per observation: landmark id in the best particle, -1
};

class FastSlam {
 public:
  explicit FastSlam(const SlamOptions& options, const LandmarkShape& shape = {});

  // Step 1. `odometry_delta`: the odometry's motion since the previous scan, in the previous
  // robot frame; nullopt: one step of the random-walk model (laser-only mode). Motions of
  // scans without an update accumulate; the poses are drawn from their sum in update().
  void predict(const std::optional<Pose2>& odometry_delta);

  // Step 1 with a measured motion (scan matching, slam.motion; beyond the paper): `motion` since
  // the previous scan, its delta and covariance in the previous robot frame. Accumulates like
  // odometry; update() then draws from the accumulated covariance instead of the odometry noise
  // model. Odometry and measured steps may be mixed between two updates (the odometry's part
  // then gets the odometry model's covariance).
  void predict_measured(const MotionEstimate& motion);

  // Replaces the motion accumulated by predict()/predict_measured() since the last update by a
  // better estimate of it (odometry fused with scan matching). Random-walk steps are kept.
  void replace_pending_motion(const MotionEstimate& motion);

  // A scan without an update: every particle's path records its pose moved by the motion
  // accumulated since the last update (no sampling; O(N)).
  void coast(double t_s);

  // The odometry motion accumulated since the last update (identity when none).
  const Pose2& pending_motion() const { return odometry_motion_; }

  // Steps 2-4 for the scan taken at `scan.t_s`. `observations` are in the scan's sensor frame;
  // the sensor pose of a particle is its pose * scan.sensor_in_robot. Appends every particle's
  // pose to its path.
  SlamUpdate update(const std::vector<LandmarkObservation>& observations, const LaserScan& scan);

  const std::vector<Particle>& particles() const { return particles_; }
  // The particle with the highest weight (after resampling: a copy of the one before it).
  const Particle& best() const { return particles_[best_]; }
  size_t best_index() const { return best_; }
  // Weighted mean pose (heading averaged on the circle) at the last update, and moved by the
  // pending motion (the estimate for the latest scan).
  Pose2 mean_pose() const;
  Pose2 predicted_mean_pose() const;
  double effective_sample_size() const;
  const SlamOptions& options() const { return options_; }
  const LandmarkShape& shape() const { return shape_; }

 private:
  void count_evidence(Particle& p, const Pose2& sensor, const LaserScan& scan,
                      SlamUpdate& stats) const;
  void resample();
  void make_pending_measured();

  SlamOptions options_;
  LandmarkShape shape_;
  std::vector<Particle> particles_;
  size_t best_ = 0;
  Rng rng_;
  int next_id_ = 0;
  bool has_odometry_motion_ = false;  // predict() had odometry since the last update
  Pose2 odometry_motion_;             // its accumulated delta
  // The pending motion was given (in part) by predict_measured(); its covariance then is
  // measured_cov_ (previous robot frame).
  bool measured_ = false;
  Eigen::Matrix3d measured_cov_ = Eigen::Matrix3d::Zero();
  int random_walk_steps_ = 0;     // predict() calls without odometry since then
  Pose2 evidence_pose_;           // mean pose at the last evidence step
  double evidence_t_s_ = -1e300;  // time of the last evidence step
  bool first_update_ = true;
};

}  // namespace parkmap
