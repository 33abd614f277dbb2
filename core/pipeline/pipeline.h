#pragma once
// The whole method on one scan at a time (DESIGN.md data flow; paper fig. 1):
//   1. vehicle detection: stage 1 (clustering, split-and-merge, pose histogram peaks) and
//      stage 2 (edge filtering, vehicle support gating) (section 3);
//   2. rescue (4.1): stage-2 rejected hypotheses similar (min(f, g) > threshold) to a vehicle
//      already accepted in the map become observations of it;
//   3. FastSLAM with the accepted vehicles as landmarks, odometry as the motion model, or a
//      random walk without odometry (sections 2, 4); beyond the paper, slam.motion puts scan
//      matching against a local submap in the motion model (laser only, or fused with the
//      odometry; core/pipeline/laser_motion.h);
//   4. map construction: the particles' hypotheses merged into one map (section 4), every
//      mapping.merge_every_scans scans and on demand.
// World frame: the robot pose at the first scan is the origin (section 1).
// Not thread-safe: one Pipeline per thread. The Frames it returns are immutable and may be
// read on any thread.
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "core/detection/tree_extractor.h"
#include "core/detection/vehicle_detector.h"
#include "core/mapping/confirmations.h"
#include "core/mapping/map_refinement.h"
#include "core/pipeline/frame.h"
#include "core/pipeline/laser_motion.h"
#include "core/pipeline/params.h"
#include "core/pipeline/scan_links.h"
#include "core/pipeline/structure_context.h"
#include "core/revisit/online_map_localiser.h"
#include "core/revisit/saved_map_structure.h"
#include "core/slam/fast_slam.h"

namespace parkmap {

class Pipeline {
 public:
  explicit Pipeline(const Params& params);

  // One scan with the odometry at its time (nullopt: none; laser-only mode for that step).
  std::shared_ptr<const Frame> step(const LaserScan& scan, const std::optional<Odometry>& odometry);

  // The same with the scan's detection already computed (by this params' detector), e.g.
  // to re-run only SLAM and mapping after a change of their parameters.
  std::shared_ptr<const Frame> step(const LaserScan& scan, const std::optional<Odometry>& odometry,
                                    std::shared_ptr<const Detection> detection);

  // The merged map now (section 4) with the weighted-mean trajectory, the params and the
  // number of scans; `source_log` names the log in map.json. With mapping.refine_passes > 0
  // (vehicles) the map and the trajectory are then refined by least squares over every update
  // step's observations (map_refinement.h); `refinement` (optional) receives its report.
  VehicleMap build_map(const std::string& source_log = "",
                       MapRefinement* refinement = nullptr) const;

  // A later visit (issue 20): call before the first step. The final map and trajectory come out
  // in `saved`'s frame: the run starts at saved->initial_pose there, and its refinement is
  // anchored by matching every update step's scan against the saved structure
  // (core/revisit/map_localisation.h). The filter itself, and the frames it streams, stay in
  // the run's own frame (first pose at the origin). Needs mapping.refine_scan_links (the steps'
  // scan points). With `track_live` (and a known saved->initial_pose) every new update step is
  // also tracked through the saved structure as it comes (OnlineMapLocaliser, from the step's
  // mean pose and scan points): each Frame then carries the tracking (Frame::saved_tracking)
  // and its run->saved transforms so far (Frame::saved_transforms), which place the live map
  // in the saved frame (the studio).
  void localise_in(std::shared_ptr<const SavedMapStructure> saved, bool track_live = false);

  const Params& params() const { return params_; }
  const FastSlam& slam() const { return slam_; }
  int64_t scans() const { return scans_; }
  // The latest frame (null before the first step).
  const std::shared_ptr<const Frame>& last_frame() const { return last_; }
  // Weighted-mean and best-particle trajectories, one pose per scan. The mean is the filter's
  // estimate at each scan as it ran (what the studio shows live).
  const SharedPath& mean_trajectory() const { return mean_trajectory_; }
  // The weighted mean of the current particles' whole paths, one pose per scan: the path
  // estimate that goes with the map (later observations, e.g. a closed loop, correct earlier
  // poses through the particles' ancestry). This is trajectory.csv. O(N * scans).
  Trajectory smoothed_trajectory() const;
  const SharedPath& best_trajectory() const { return slam_.best().path; }
  // Dead reckoning in the world frame (the odometry relative to its reading at the first scan
  // with odometry), one pose per scan that had odometry.
  const SharedPath& odometry_trajectory() const { return odometry_trajectory_; }
  // Every update step as the refinement keeps it (its scan points only with loop.enabled and
  // mapping.refine_scan_links), for the occupancy grid (core/grid/grid_builder.h).
  const RefinementSteps& refinement_steps() const { return steps_; }

 private:
  std::shared_ptr<const Frame> run_step(const LaserScan& scan,
                                        const std::optional<Odometry>& odometry,
                                        std::shared_ptr<const Detection> detection,
                                        double detect_ms,
                                        std::shared_ptr<const LandmarkExtraction> points = nullptr);
  std::vector<LandmarkObservation> observations(const Detection& detection,
                                                const std::vector<Rescue>& rescued) const;
  // The best particle's landmarks with at least `min_observations` near the sensor, in its frame.
  std::vector<AcceptedVehicle> accepted_in_view(const Pose2& sensor_pose,
                                                int min_observations) const;
  std::shared_ptr<const VehicleMap> merge_map() const;
  // The pose that places this scan in the structure context: the odometry's (in its frame), or
  // without odometry the laser odometry's (`scan_matched`); nullopt where neither is continuous
  // with the previous scan's.
  struct ContextMotion {
    Pose2 pose;
    bool scan_matched = false;
  };
  std::optional<ContextMotion> context_pose(const std::optional<Odometry>& odometry) const;
  // Moves the filter by this scan's motion and decides whether it updates (slam.motion).
  bool move(const LaserScan& scan, const std::optional<Odometry>& odometry, bool odometry_linked,
            Frame& frame);
  void record_step(const LaserScan& scan, const std::optional<Odometry>& odometry,
                   bool odometry_linked, const std::vector<LandmarkObservation>& obs);
  MapRefinement refine(VehicleMap& map) const;

  Params params_;
  VehicleDetector detector_;
  // Set when params.pipeline.landmarks == 1: tree trunks replace vehicles (issue 10).
  std::optional<TreeExtractor> trees_;
  FastSlam slam_;
  // Scan matching as the motion (slam.motion other than odometry); absent otherwise.
  std::optional<LaserMotion> laser_;
  StructureContext structure_context_;  // recent scans for the structure checks (issue 19)
  bool context_scan_matched_ = false;   // ... placed by the laser odometry's poses (context_pose)
  // The refinement's scan-matching links (mapping.refine_scan_links); absent when off.
  std::optional<ScanLinker> scan_links_;
  // The last scan link, and the scans whose link was rejected (frame.h).
  std::shared_ptr<const ScanLinkView> scan_link_;
  std::shared_ptr<const std::vector<int64_t>> rejected_links_ =
      std::make_shared<const std::vector<int64_t>>();
  bool laser_measured_ = false;      // laser only: this scan's motion came from LaserMotion
  bool last_step_by_laser_ = false;  // the last refinement step's motion came from scan matching
  int64_t scans_ = 0;
  // Landmarks confirmed by scans between update steps (mapping.confirmations_per_observation).
  Confirmations confirmed_;
  std::optional<Odometry> previous_odometry_;
  std::optional<Pose2> odometry_origin_;  // odometry pose at the first scan that had one
  Pose2 odometry_origin_world_;           // the world pose the robot had then
  SharedPath mean_trajectory_;
  SharedPath odometry_trajectory_;
  std::shared_ptr<const VehicleMap> map_;
  int64_t map_index_ = -1;
  std::shared_ptr<const Frame> last_;
  // Every update step's observations, for the refinement of the final map (map_refinement.h).
  RefinementSteps steps_;
  std::shared_ptr<const SavedMapStructure> saved_;  // a saved map to localise in (issue 20)
  std::optional<OnlineMapLocaliser> tracker_;       // its live tracking (localise_in)
  SharedPath saved_transforms_;                     // its transform after each tracked step
  Pose2 tracked_path_;  // the tracking's dead reckoning at the last step (record_step)
};

}  // namespace parkmap
