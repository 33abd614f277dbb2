#pragma once
// Tracking a run's update steps through a saved map's structure one step at a time (issue 20):
// the extended Kalman filter of localise_steps (map_localisation.h), fed as the steps arrive, so
// a live second visit knows where it is in the first visit's frame while driving. Beyond the
// paper (which maps each visit afresh).
#include <optional>

#include "core/geometry/pose2.h"
#include "core/mapping/pose_prior.h"
#include "core/revisit/map_localisation_options.h"
#include "core/revisit/saved_map_structure.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/scanmatch/scan_points.h"
#include "core/slam/motion_estimate.h"
#include "core/slam/slam_options.h"

namespace parkmap {

// Where the tracker is after its last step. A value: frames carry copies.
struct MapTracking {
  MotionEstimate estimate;  // robot pose (delta) and covariance, saved map's frame
  Pose2 run_pose;           // the last step's pose in the run's frame
  // Run frame -> saved frame now: estimate.delta * run_pose.inverse(). The run's drift since
  // the start is what this corrects (identity = the two frames agree).
  Pose2 run_to_saved;
  int steps = 0;  // steps tried (those with scan points)
  int used = 0;   // matches used (accepted, within the gate)
  int gated = 0;  // accepted matches refused by the gate
  // The score of the last match tried (accepted or not; -1 before the first), and the steps
  // with points since the last match used (all of them before the first).
  double last_score = -1.0;
  int steps_since_fix = 0;
  double mean_score = 0.0;  // of the matches used
  double step_ms = 0.0;     // time of the last step (set by the caller that times it)
};

// One step of the filter: what step() did with the scan.
struct MapTrackingStep {
  bool matched = false;  // the step had points and the match was accepted
  // The match used as a prior (pose and covariance in the saved frame, score); nullopt when
  // the step had no points, the match failed, or the gate refused it. Its `step` is left 0.
  std::optional<PosePrior> prior;
};

class OnlineMapLocaliser {
 public:
  // `run_to_saved`: the start, run frame -> saved frame (the first step's estimate is
  // run_to_saved * its run pose, with revisit.initial_sigma_*).
  OnlineMapLocaliser(const Pose2& run_to_saved, const ScanMatchOptions& options,
                     const SlamOptions& slam, const MapLocalisationOptions& revisit);

  // The next step: `run_pose` in the run's frame (what the transform is made from) and
  // `path_pose` the step's pose along a smooth path of the run (any frame: the motion factors'
  // dead reckoning, the scan links or the odometry), whose relative motion from the previous
  // step's is the prediction, with the odometry model's noise of it (slam.odom_noise_*): a
  // particle filter's mean pose jumps at resampling, and each jump would move the prediction.
  // `points` is the step's scan in the robot frame (null: predicted only), matched against
  // `saved.structure` from the prediction; an accepted match within revisit.gate_chi2 updates
  // the estimate. Not thread-safe; copies are independent.
  MapTrackingStep step(const Pose2& run_pose, const Pose2& path_pose, const ScanPoints* points,
                       const SavedMapStructure& saved);

  const MapTracking& tracking() const { return state_; }
  // Records how long the last step took (MapTracking::step_ms; the caller times it).
  void set_step_ms(double ms) { state_.step_ms = ms; }
  bool started() const { return started_; }

 private:
  ScanMatchOptions options_;
  SlamOptions slam_;
  MapLocalisationOptions revisit_;
  Pose2 start_;
  bool started_ = false;
  Pose2 path_pose_;  // the last step's path_pose
  double score_sum_ = 0.0;
  MapTracking state_;
};

}  // namespace parkmap
