#pragma once
// What the worker hands the UI for one scan: the record, where it was taken, and (when the
// pipeline runs) the pipeline's Frame. Immutable once published; shared between threads.
#include <memory>

#include "app/studio/run_history.h"
#include "app/studio/truth_score.h"
#include "core/detection/detection.h"
#include "core/detection/vehicle_model_options.h"
#include "core/geometry/pose2.h"
#include "core/io/gps.h"
#include "core/io/scan_record.h"
#include "core/landmark/landmark_kind.h"
#include "core/pipeline/frame.h"
#include "core/pipeline/online_refiner.h"

namespace parkmap::studio {

struct StudioFrame {
  int index = 0;         // scan index in the log
  int scan_count = 0;    // scans in the log (so far, for a live source)
  double t_s = 0.0;      // scan time
  double t0_s = 0.0;     // time of the first scan of the log
  double t_end_s = 0.0;  // time of the last scan of the log (so far)
  std::shared_ptr<const ScanRecord> record;
  Pose2 robot_world;   // robot pose in the world frame: the particles' weighted mean
  Pose2 sensor_world;  // robot_world * scan.sensor_in_robot
  // Vehicle detection on this scan (section 3), with its pose histogram when the worker had
  // time to keep one (not every scan while playing as fast as possible).
  std::shared_ptr<const Detection> detection;
  // False while new detection options are shown before the log was re-run with them (then
  // `pipeline` is from the old options).
  bool detection_is_current = true;
  double detect_ms = 0.0;                 // time the pipeline's detection took
  std::shared_ptr<const Frame> pipeline;  // the pipeline's frame (SLAM, map); may be null
  // The trajectory pipeline->map was made along when it is the refined map of the log's last
  // scan (Pipeline::build_map); null otherwise: then it is pipeline->mean_trajectory.
  std::shared_ptr<const Trajectory> map_trajectory;
  // The pose graph's newest online solve (core/pipeline/online_refiner.h) when pipeline->map is
  // its map (a solve of the scans up to this one, loop.online_every_steps); null otherwise.
  // The corrected path: corrected_trajectory (refined_frame.h).
  std::shared_ptr<const OnlineMap> online;
  VehicleModelOptions vehicle;  // the vehicle size the pipeline assumed
  // What the pipeline maps on this log (pipeline.landmarks resolved for the log).
  LandmarkKind landmarks = LandmarkKind::kVehicles;
  // The run's per-scan samples so far (statistics plots); shared, thread-safe, still growing.
  std::shared_ptr<const RunHistory> history;
  // The ground truth of the log (null without one; File > Open truth or NAME.truth.json beside
  // NAME.log) and this scan's `detection` scored against it (null without a truth, on a tree
  // log, or when the truth has no pose at this scan's time).
  std::shared_ptr<const Truth> truth;
  std::shared_ptr<const ScanScore> score;
  // The log's GPS fixes (null without GPS), shared by every frame of the log.
  std::shared_ptr<const std::vector<GpsFix>> gps;
};

}  // namespace parkmap::studio
