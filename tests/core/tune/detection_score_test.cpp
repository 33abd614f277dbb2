// The tune's detection score: the counts of eval-detect's definitions, whatever the threads.
#include "core/tune/detection_score.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/detection/vehicle_detector.h"
#include "core/io/log_open.h"
#include "core/io/scan_points_export.h"
#include "core/sim/presets.h"
#include "core/sim/simulated_log.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

class DetectionScore : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::binary_dir() + "/detection_score_test-" + std::to_string(::getpid());
    fs::create_directories(dir_);
    SimOptions o;
    o.scans = 150;
    write_simulated_log(preset_layout("garage"), o, 3, log(), truth());
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string log() { return dir_ + "/garage.log"; }
  static std::string truth() { return dir_ + "/garage.truth.json"; }
  static DetectionCase make(int every = 1) {
    auto source = open_log(log());
    return make_detection_case(*source, load_truth_file(truth()), truth(), every);
  }
  static inline std::string dir_;
};

// The same counts as scoring each scan by hand with accumulate_detection (eval-detect's loop).
TEST_F(DetectionScore, CountsAsEvalDetectDoes) {
  const Params params;
  const DetectionCase c = make();
  ASSERT_EQ(c.scans.size(), 150u);
  DetectionEval expected;
  VehicleDetector detector(params.vehicle, params.segmentation, params.histogram, params.gating,
                           params.structure);
  const Truth t = load_truth_file(truth());
  auto source = open_log(log());
  while (auto r = source->next()) {
    const auto v = vehicles_in_sensor_frame(t.vehicles, *pose_at(t.trajectory, r->scan.t_s),
                                            r->scan.sensor_in_robot);
    accumulate_detection(r->scan, detector.detect(r->scan), v, DetectionMatchOptions{}, expected);
  }
  ASSERT_GT(expected.stage2.hypotheses, 100);
  for (int jobs : {1, 2, 3}) {
    SCOPED_TRACE(jobs);
    const DetectionEval e = score_detection({c}, params, jobs);
    EXPECT_EQ(e.scans, expected.scans);
    EXPECT_EQ(e.stage2.hypotheses, expected.stage2.hypotheses);
    EXPECT_EQ(e.stage2.matched, expected.stage2.matched);
    EXPECT_EQ(e.stage2.seen, expected.stage2.seen);
    EXPECT_EQ(e.stage2.seen_matched, expected.stage2.seen_matched);
    EXPECT_EQ(e.stage1.hypotheses, expected.stage1.hypotheses);
    EXPECT_NEAR(e.stage2.sum_centre_err_m, expected.stage2.sum_centre_err_m, 1e-9);
  }
}

// Two cases pool their counts; every-th scans thin the case.
TEST_F(DetectionScore, PoolsCasesAndThinsScans) {
  const Params params;
  const DetectionCase all = make(), half = make(2);
  EXPECT_EQ(half.scans.size(), 75u);
  const DetectionEval a = score_detection({all}, params, 2);
  const DetectionEval h = score_detection({half}, params, 2);
  const DetectionEval both = score_detection({all, half}, params, 2);
  EXPECT_EQ(both.scans, a.scans + h.scans);
  EXPECT_EQ(both.stage2.matched, a.stage2.matched + h.stage2.matched);
  EXPECT_EQ(both.stage2.seen, a.stage2.seen + h.stage2.seen);
}

// A worse option scores worse: every hypothesis needs support above 1.5 of L l (eq. 1): nothing
// passes stage 2, recall falls to 0.
TEST_F(DetectionScore, AnImpossibleThresholdLosesEveryVehicle) {
  Params p;
  p.gating.support_threshold = 1.5;
  const DetectionEval e = score_detection({make()}, p, 2);
  EXPECT_EQ(e.stage2.hypotheses, 0);
  EXPECT_DOUBLE_EQ(e.stage2.recall(), 0.0);
}

TEST_F(DetectionScore, StopEndsEarly) {
  int calls = 0;
  const DetectionEval e = score_detection({make()}, Params{}, 1, [&] { return ++calls > 10; });
  EXPECT_EQ(e.scans, 10);
}

TEST(TuneObjective, IsF1LessThePrecisionShortfall) {
  EXPECT_DOUBLE_EQ(f1_score(1.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(f1_score(0.0, 0.0), 0.0);
  EXPECT_NEAR(f1_score(0.5, 1.0), 2.0 / 3.0, 1e-12);
  const TuneObjectiveOptions o;  // floor 0.97, penalty 1
  EXPECT_NEAR(tune_objective(0.98, 0.9, o), f1_score(0.98, 0.9), 1e-12);
  EXPECT_NEAR(tune_objective(0.90, 0.9, o), 0.9 - 0.07, 1e-12);
  TuneObjectiveOptions hard{0.97, 10.0};
  EXPECT_NEAR(tune_objective(0.96, 1.0, hard), f1_score(0.96, 1.0) - 0.1, 1e-12);
}

}  // namespace
}  // namespace parkmap
