#include "app/studio/truth_score.h"

#include "core/io/scan_points_export.h"

namespace parkmap::studio {

std::optional<ScanScore> score_scan(const Truth& truth, const LaserScan& scan,
                                    const Detection& detection,
                                    const DetectionMatchOptions& options) {
  // The same pose look-up and frame change as cmd_eval_detect.cpp, so the sums agree.
  const std::optional<Pose2> robot = pose_at(truth.trajectory, scan.t_s);
  if (!robot) return std::nullopt;
  ScanScore s;
  s.vehicles = vehicles_in_sensor_frame(truth.vehicles, *robot, scan.sensor_in_robot);
  accumulate_detection(scan, detection, s.vehicles, options, s.eval, &s.errors);
  return s;
}

double position_error_m(const Truth& truth, const TimedPose& p) {
  const std::optional<Pose2> t = pose_at(truth.trajectory, p.t_s);
  return t ? (t->translation() - p.pose.translation()).norm() : -1.0;
}

}  // namespace parkmap::studio
