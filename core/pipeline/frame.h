#pragma once
// Everything the views show for one scan: an immutable snapshot the pipeline hands out as a
// std::shared_ptr<const Frame>, so the studio's UI thread can draw it while the worker thread
// computes the next one. Growing things are shared, not copied: landmark maps are persistent
// trees, trajectories share their frozen chunks (core/slam/shared_path.h), the merged map is
// shared between the frames until it is rebuilt.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/landmark_extractor.h"
#include "core/geometry/pose2.h"
#include "core/mapping/rescue.h"
#include "core/mapping/vehicle_map.h"
#include "core/pipeline/loop_closure_view.h"
#include "core/pipeline/scan_link_view.h"
#include "core/revisit/online_map_localiser.h"
#include "core/scan/laser_scan.h"
#include "core/scan/odometry.h"
#include "core/scanmatch/scan_match_result.h"
#include "core/slam/fast_slam.h"

namespace parkmap {

struct GridMap;  // core/grid/grid_map.h (OpenCV): only a pointer here

struct StageTimings {
  double detect_ms = 0.0;  // clustering, segmentation, histogram, gating (section 3)
  double slam_ms = 0.0;    // rescue (4.1) and the FastSLAM step (2, 4)
  double map_ms = 0.0;     // merging the particles into the map (4), when it ran
  double total_ms = 0.0;
};

struct ParticleView {
  Pose2 pose;           // robot, world frame
  double weight = 0.0;  // normalised
};

struct Frame {
  int64_t index = 0;  // scans stepped before this one
  double t_s = 0.0;
  std::shared_ptr<const LaserScan> scan;
  std::optional<Odometry> odometry;
  // The scan match of this step (slam.motion scan matching or fused; nullopt when none ran),
  // whether its motion moved the particles (false: rejected, the odometry or holding still
  // instead), and its time (matching and submap insertion).
  std::optional<ScanMatchResult> scan_match;
  bool scan_match_used = false;
  double scan_match_ms = 0.0;
  // The refinement's scan link (scan_links.h) of the last update step up to this scan (its
  // `scan` is this frame's index when this scan was one); null before the first or with
  // mapping.refine_scan_links off. Shared by the frames until the next update step.
  std::shared_ptr<const ScanLinkView> scan_link;
  // The scans so far whose scan link was rejected (ScanLinkView::rejected), increasing; shared
  // until the next rejection. Never null.
  std::shared_ptr<const std::vector<int64_t>> rejected_links;
  std::shared_ptr<const Detection> detection;  // sensor frame of the scan
  // Stage-2 rejected hypotheses taken as observations of known vehicles (4.1).
  std::vector<Rescue> rescued;
  // Per hypothesis of `detection`: the landmark id the best particle associated it with (or
  // started), -1 when it was not used (rejected and not rescued, or ambiguous).
  std::vector<int> hypothesis_landmark;
  // Point landmarks (pipeline.landmarks = trees): the extracted trunks and their observations,
  // sensor frame; `detection` is then empty. Null with vehicles.
  std::shared_ptr<const LandmarkExtraction> landmarks;

  std::vector<ParticleView> particles;
  size_t best_particle = 0;
  Pose2 mean_pose;    // weighted mean robot pose, world frame
  Pose2 best_pose;    // the best particle's robot pose
  Pose2 sensor_pose;  // mean_pose * scan->sensor_in_robot
  // Whether FastSLAM updated on this scan (slam.update_distance_m / update_angle_rad); on
  // the other scans the particles only move with the odometry and the detection is unused.
  bool updated = false;
  double neff = 0.0;  // effective sample size after the update, before resampling
  bool resampled = false;
  SlamUpdate slam;  // what the update did

  // The best particle's landmarks (mean and covariance, world frame): an O(1) shared snapshot.
  LandmarkMap best_landmarks;
  // The merged map (section 4), rebuilt every mapping.merge_every_scans scans; built from the
  // particles of scan `map_index`. Its trajectory is left empty (see mean_trajectory).
  std::shared_ptr<const VehicleMap> map;
  int64_t map_index = -1;
  // The loop closures of the refinement (Pipeline::build_map), accepted and refused, with the
  // submaps' origins; null on every frame but one carrying the refined map.
  std::shared_ptr<const LoopClosureView> loop_closures;
  // The final map's occupancy grid (core/grid/grid_builder.h: the steps' surfaces along the
  // refined trajectory, vehicles taken out); set with the refined map on a log's last scan,
  // null elsewhere and with grid.enabled false.
  std::shared_ptr<const GridMap> grid;

  // A later visit tracked live in a saved map (Pipeline::localise_in with track_live): the
  // tracker after the last update step up to this scan; nullopt otherwise and before the first.
  std::optional<MapTracking> saved_tracking;
  // Its run->saved transform after every tracked step so far (t_s: the step's scan time);
  // empty without tracking.
  SharedPath saved_transforms;

  SharedPath mean_trajectory;  // weighted mean pose at every scan so far
  SharedPath best_trajectory;  // the best particle's path (its ancestry) so far
  StageTimings timings;
};

}  // namespace parkmap
