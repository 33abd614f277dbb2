#pragma once
// What the worker hands the UI for one scan: the record, where it was taken, and (when the
// pipeline runs) the pipeline's Frame. Immutable once published; shared between threads.
#include <memory>

#include "core/geometry/pose2.h"
#include "core/io/scan_record.h"

namespace parkmap::studio {

struct StudioFrame {
  int index = 0;         // scan index in the log
  int scan_count = 0;    // scans in the log (so far, for a live source)
  double t_s = 0.0;      // scan time
  double t0_s = 0.0;     // time of the first scan of the log
  double t_end_s = 0.0;  // time of the last scan of the log (so far)
  std::shared_ptr<const ScanRecord> record;
  Pose2 robot_world;   // robot pose in the world frame (SLAM mean if available, else odometry)
  Pose2 sensor_world;  // robot_world * scan.sensor_in_robot
};

}  // namespace parkmap::studio
