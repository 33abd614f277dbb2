// Issue 3's accuracy bars on one lap of every simulator preset, two seeds each, default
// params, every 10th scan: stage-2 precision >= 0.95 and recall of the seen vehicles >= 0.85;
// stage 1 alone has visibly lower precision (the effect of the paper's figs. 6-7).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/detection/detection_eval.h"
#include "core/detection/vehicle_detector.h"
#include "core/pipeline/params.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"

namespace parkmap {
namespace {

struct Case {
  const char* preset;
  uint64_t seed;
  double min_recall;  // the 0.85 unless a deviation is documented at the case
};

DetectionEval evaluate(const Case& c, int every) {
  SimOptions options;  // one lap, 1 deg resolution (181 beams)
  Simulator sim(preset_layout(c.preset), options, c.seed);
  const std::vector<OrientedBox> world = sim.truth_vehicles().vehicles;
  const Params p;
  VehicleDetector detector(p.vehicle, p.segmentation, p.histogram, p.gating, p.structure);
  DetectionEval eval;
  for (int k = 0; auto s = sim.next(); ++k) {
    if (k % every != 0) continue;
    const LaserScan& scan = s->record.scan;
    const auto vehicles = vehicles_in_sensor_frame(world, s->truth_pose.pose, scan.sensor_in_robot);
    accumulate_detection(scan, detector.detect(scan), vehicles, DetectionMatchOptions{}, eval);
  }
  return eval;
}

class DetectionAccuracy : public ::testing::TestWithParam<Case> {};

TEST_P(DetectionAccuracy, MeetsTheBars) {
  const Case& c = GetParam();
  const DetectionEval e = evaluate(c, 10);
  const StageStats &s1 = e.stage1, &s2 = e.stage2;
  char line[256];
  std::snprintf(line, sizeof line,
                "%-11s seed %d: %ld scans, stage1 P=%.3f R=%.3f | stage2 P=%.3f R=%.3f (%ld/%ld "
                "seen) centre %.3f m axis %.2f deg\n",
                c.preset, static_cast<int>(c.seed), e.scans, s1.precision(), s1.recall(),
                s2.precision(), s2.recall(), s2.seen_matched, s2.seen, s2.mean_centre_err_m(),
                rad2deg(s2.mean_axis_err_rad()));
  std::fputs(line, stdout);
  ASSERT_GT(s2.seen, 80) << "too few seen vehicles for a meaningful recall";
  EXPECT_GE(s2.precision(), 0.95) << line;
  EXPECT_GE(s2.recall(), c.min_recall) << line;
  EXPECT_LE(s1.precision(), 0.5 * s2.precision()) << line;  // stage 1 alone: far lower
  // Stage 2 only removes hypotheses, but it refines the poses it accepts (pose_refinement.h),
  // which can bring a peak that missed the tolerances within them: angled seed 2 matches 121 of
  // 127 seen vehicles at stage 2 and 120 at stage 1. At most 2 % of the seen vehicles that way.
  EXPECT_GE(s1.seen_matched, s2.seen_matched - s2.seen / 50) << line;
  // Pose accuracy of the matches (the tolerances are 0.4 m and 8 deg).
  EXPECT_LT(s2.mean_centre_err_m(), 0.25) << line;
  EXPECT_LT(rad2deg(s2.mean_axis_err_rad()), 2.0) << line;
}

INSTANTIATE_TEST_SUITE_P(
    PresetsAndSeeds, DetectionAccuracy,
    ::testing::Values(Case{"surface-lot", 1, 0.85}, Case{"surface-lot", 2, 0.85},
                      Case{"garage", 1, 0.85}, Case{"garage", 2, 0.85}, Case{"street", 1, 0.85},
                      Case{"street", 2, 0.85}, Case{"angled", 1, 0.85}, Case{"angled", 2, 0.85}),
    [](const ::testing::TestParamInfo<Case>& i) {
      std::string name = std::string(i.param.preset) + "_seed" + std::to_string(i.param.seed);
      for (char& ch : name) ch = ch == '-' ? '_' : ch;
      return name;
    });

}  // namespace
}  // namespace parkmap
