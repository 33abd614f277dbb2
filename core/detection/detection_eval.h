#pragma once
// Accuracy of vehicle detection against ground truth (issue 3): per stage, precision of the
// hypotheses, recall of the vehicles that are "seen" in each scan, and pose errors.
//   - A truth vehicle is seen in a scan when at least min_side_seen_m of each of two adjacent
//     sides (one long side and one short side) is hit by beams. The hit length of a side is the
//     stretch its hits cover, where two hits (neighbours along the side) farther apart than
//     max_hit_spacing_m leave the stretch between them unobserved: a side seen at grazing
//     incidence with two or three scattered hits metres apart is not seen, by any detector.
//   - A hypothesis matches a truth vehicle when its centre is within centre_tolerance_m and its
//     axis within axis_tolerance_rad (modulo pi); matching is one-to-one, nearest first.
//   - A hypothesis that matches none is on a vehicle when at least half its box's area lies in
//     a truth vehicle's box: a vehicle placed or sized off (a van's car-length box from its seen
//     end, 0.5-0.7 m off along it), not structure taken for one. precision_not_structure()
//     counts those as right; precision() does not (issue 19 reports both).
//   - Stage 1 = every histogram peak (its cell pose); stage 2 = the accepted hypotheses (their
//     refined boxes).
// Everything here is plain computation on values: reusable by the CLI, the tests, the studio.
#include <utility>
#include <vector>

#include "core/detection/detection.h"
#include "core/geometry/angle.h"
#include "core/geometry/oriented_box.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

struct DetectionMatchOptions {
  double centre_tolerance_m = 0.4;
  double axis_tolerance_rad = deg2rad(8.0);
  double min_side_seen_m = 0.5;
  double hit_tolerance_m = 0.1;    // a beam endpoint this close to a side hits it
  double max_hit_spacing_m = 0.3;  // neighbouring hits farther apart do not cover the stretch
};

struct StageStats {
  long hypotheses = 0;            // counted hypotheses (stage 1: all, stage 2: accepted)
  long matched = 0;               // of them, matching some truth vehicle (seen or not)
  long seen = 0;                  // seen truth vehicles, summed over scans
  long seen_matched = 0;          // of them, matched by a hypothesis
  long on_vehicle = 0;            // hypotheses matching none, on a truth vehicle (above)
  double sum_centre_err_m = 0.0;  // over matched hypotheses
  double sum_axis_err_rad = 0.0;

  // Adds another run's counts (pooling logs, threads or scans).
  StageStats& operator+=(const StageStats& o) {
    hypotheses += o.hypotheses;
    matched += o.matched;
    seen += o.seen;
    seen_matched += o.seen_matched;
    on_vehicle += o.on_vehicle;
    sum_centre_err_m += o.sum_centre_err_m;
    sum_axis_err_rad += o.sum_axis_err_rad;
    return *this;
  }
  // Precision is 1 and recall 1 when there is nothing to count (no hypothesis / nothing seen).
  double precision() const { return hypotheses ? double(matched) / double(hypotheses) : 1.0; }
  double recall() const { return seen ? double(seen_matched) / double(seen) : 1.0; }
  // The share of hypotheses that are on a vehicle, matched or not: 1 - structure's share.
  double precision_not_structure() const {
    return hypotheses ? double(matched + on_vehicle) / double(hypotheses) : 1.0;
  }
  double mean_centre_err_m() const { return matched ? sum_centre_err_m / double(matched) : 0.0; }
  double mean_axis_err_rad() const { return matched ? sum_axis_err_rad / double(matched) : 0.0; }
};

struct DetectionEval {
  long scans = 0;
  StageStats stage1, stage2;
};

// The truth vehicles (world frame) expressed in the sensor frame of a scan taken with the robot
// at `robot_pose` (world) and the sensor mounted at `sensor_in_robot`. Axes stay modulo pi.
std::vector<OrientedBox> vehicles_in_sensor_frame(const std::vector<OrientedBox>& world_vehicles,
                                                  const Pose2& robot_pose,
                                                  const Pose2& sensor_in_robot);

// Per vehicle (sensor frame): whether the scan sees it by the definition above.
std::vector<bool> seen_vehicles(const LaserScan& scan, const std::vector<OrientedBox>& vehicles,
                                const DetectionMatchOptions& options);

// What stage 2 got wrong on one scan, for diagnosis (eval-detect --errors, tuning).
struct DetectionErrors {
  std::vector<int> missed;          // seen truth vehicles (indices) no accepted hypothesis matches
  std::vector<int> false_accepted;  // accepted hypotheses (indices) matching no truth vehicle
  // Stage 2's one-to-one matches: (hypothesis index in the Detection, truth vehicle index).
  std::vector<std::pair<int, int>> matched;
};

// Adds one scan's detection to `eval`; `vehicles` and the detection in the sensor frame. When
// `errors` is given it receives this scan's stage-2 misses and false acceptances.
void accumulate_detection(const LaserScan& scan, const Detection& detection,
                          const std::vector<OrientedBox>& vehicles,
                          const DetectionMatchOptions& options, DetectionEval& eval,
                          DetectionErrors* errors = nullptr);
// The same with `seen` = seen_vehicles(scan, vehicles, options) computed beforehand: it does not
// depend on the detection, so a tune that scores many detections of one scan computes it once.
void accumulate_detection(const std::vector<bool>& seen, const Detection& detection,
                          const std::vector<OrientedBox>& vehicles,
                          const DetectionMatchOptions& options, DetectionEval& eval,
                          DetectionErrors* errors = nullptr);

}  // namespace parkmap
