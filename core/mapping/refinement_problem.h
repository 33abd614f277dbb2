#pragma once
// The pose graph of the refinement (map_refinement.h) over one state: step poses, vehicles, the
// odometry's calibration, the data association of the observations and the loop closures kept.
// Builds the graph of the current state, solves it, re-associates, restarts from another path.
// Not thread-safe; holds references to the steps and options it was made with.
#include <Eigen/Core>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/graph/loop_closure.h"
#include "core/graph/pose_graph.h"
#include "core/mapping/link_noise_scale.h"
#include "core/mapping/mapping_options.h"
#include "core/mapping/pose_prior.h"
#include "core/mapping/refinement_step.h"
#include "core/slam/slam_options.h"

namespace parkmap {

class RefinementProblem {
 public:
  // `poses`: one per step (world frame); `vehicles`: the map's; `lengths`: empty or one per
  // vehicle (measured length, <= 0 unknown; recentred(), refinement_step.h). Closures and priors
  // on steps outside the path are dropped.
  RefinementProblem(const RefinementSteps& steps, const SlamOptions& slam, const MappingOptions& o,
                    std::vector<Pose2> poses, std::vector<Pose2> vehicles,
                    const std::vector<LoopClosure>& closures, const LoopClosureOptions& loop,
                    const std::vector<PosePrior>& priors, std::vector<double> lengths = {});

  // Data association against the current vehicles: the nearest in the Mahalanobis sense of
  // the observation noise, within the gate.
  void associate();
  // The robust cost with the current associations (kept in current_cost() after each change).
  double cost() const { return graph().cost(); }
  // The cost of the current state made comparable between two states whose associations
  // differ: an observation left out costs what one at the gate would.
  double comparable_cost() const;
  // The motion links composed from the first pose (zero motion residual: a dead-reckoned
  // path). fused: each step's odometry and scan link combined by their covariances (the better
  // dead reckoning where both exist: the odometry's drift is the link's noise); else the
  // odometry alone. Without odometry between two steps, their scan link (if any) is the better
  // dead reckoning than the filter's own motion.
  std::vector<Pose2> motion_chain(bool fused) const;
  // Moves the poses onto `path` and each associated vehicle to the mean of its current
  // observations seen from there (axes averaged as doubled angles); unassociated vehicles stay.
  // The calibration starts from `calibration`.
  void restart_from(std::vector<Pose2> path, const Eigen::Vector3d& calibration);
  // Solves the pose graph of the current associations (the first pose anchors the frame) by
  // at most refine_iterations Levenberg-Marquardt steps; returns the steps taken.
  // Closures inconsistent with the rest after the solve are dropped and the graph solved again
  // (at most a few rounds).
  int solve();

  // Every step with both an odometry link and a scan link: the calibrated odometry against the
  // link at the current calibration, with their covariances (link_noise_scale.h; the links'
  // unscaled).
  std::vector<MotionPair> motion_pairs() const;
  // The factor on the scan links' and closures' covariances in the graph (>= 1; 1 at first).
  void set_link_scale(double k) { link_scale_ = k; }
  double link_scale() const { return link_scale_; }

  const std::vector<Pose2>& poses() const { return poses_; }
  const std::vector<Pose2>& vehicles() const { return vehicles_; }
  int associated() const { return static_cast<int>(associations_.size()); }
  const Eigen::Vector3d& calibration() const { return calibration_; }
  const std::vector<LoopClosure>& closures() const { return closures_; }
  int closures_dropped() const { return dropped_; }
  double current_cost() const { return cost_; }

 private:
  // An observation (step, index in the step) associated to a map vehicle. Its information is
  // recomputed from the step's noise where it is needed: kept here it tripled the association's
  // size, and there is one per observation of the log.
  struct Association {
    int step = 0, observation = 0, vehicle = 0;
  };

  // The factors of the current state: the motion links (odometry, or the laser-only random
  // walk), the scan-matching links (robust: a wrong match is one outlier among many links), and
  // every associated observation (robust against wrong associations).
  PoseGraph graph(std::vector<int>* closure_factors = nullptr) const;
  double closure_scale() const { return o_.refine_link_noise_closures ? link_scale_ : 1.0; }
  bool linked(size_t i) const {
    return steps_[i]->linked && steps_[i]->odometry && steps_[i - 1]->odometry;
  }
  // The observation's pose as seen for vehicle j: re-centred with j's measured length.
  Eigen::Vector3d z_for(const RefinementObservation& ob, size_t j) const {
    return j < lengths_.size() ? recentred(ob, lengths_[j]) : ob.z;
  }
  const RefinementObservation& observation(const Association& a) const {
    return steps_[static_cast<size_t>(a.step)]->observations[static_cast<size_t>(a.observation)];
  }

  const RefinementSteps& steps_;
  const SlamOptions& slam_;
  const MappingOptions& o_;
  const LoopClosureOptions& loop_;
  std::vector<Pose2> poses_;
  std::vector<Pose2> vehicles_;
  std::vector<LoopClosure> closures_;
  std::vector<PosePrior> priors_;
  std::vector<double> lengths_;  // per vehicle, its measured length (<= 0: unknown)
  int dropped_ = 0;
  std::vector<Pose2> motion_;
  std::vector<Eigen::Matrix3d> motion_cov_;
  std::vector<Association> associations_;
  size_t observations_ = 0;  // of all steps
  Eigen::Vector3d calibration_ = Eigen::Vector3d::Zero();
  double link_scale_ = 1.0;
  double cost_ = 0.0;  // cost() of the current state
};

}  // namespace parkmap
