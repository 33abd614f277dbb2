// The tune's map score: one pipeline run per log, evaluated as `parkmap eval --log` does.
#include "core/tune/mapping_score.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/io/log_open.h"
#include "core/pipeline/pipeline.h"
#include "core/sim/presets.h"
#include "core/sim/simulated_log.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

class MappingScoreTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::binary_dir() + "/mapping_score_test-" + std::to_string(::getpid());
    fs::create_directories(dir_);
    SimOptions o;
    o.scans = 400;
    write_simulated_log(preset_layout("garage"), o, 2, dir_ + "/g.log", dir_ + "/g.truth.json");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static MappingCase make() {
    auto source = open_log(dir_ + "/g.log");
    return make_mapping_case(*source, load_truth_file(dir_ + "/g.truth.json"));
  }
  static inline std::string dir_;
};

// The score is that of a plain pipeline run, and detections made once give the same run.
TEST_F(MappingScoreTest, MatchesAPipelineRunWithOrWithoutStoredDetections) {
  const Params params;
  MappingCase c = make();
  ASSERT_EQ(c.records.size(), 400u);
  Pipeline pipeline(params);
  for (const ScanRecord& r : c.records) pipeline.step(r.scan, r.odometry);
  const VehicleMap map = pipeline.build_map();
  const MapEval expected = evaluate_map(map.vehicles, c.truth.vehicles, c.considered);
  ASSERT_GT(expected.matched, 10);

  const MappingScore plain = score_mapping({c}, params, 1).at(0);
  EXPECT_EQ(plain.map.matched, expected.matched);
  EXPECT_EQ(plain.map.map_vehicles, expected.map_vehicles);
  EXPECT_EQ(plain.map.matched_considered, expected.matched_considered);
  EXPECT_LT(plain.trajectory.rmse_m, 0.5);
  precompute_detections(c, params);
  const MappingScore stored = score_mapping({c}, params, 1).at(0);
  EXPECT_EQ(stored.map.matched, plain.map.matched);
  EXPECT_EQ(stored.map.map_vehicles, plain.map.map_vehicles);
  EXPECT_DOUBLE_EQ(stored.trajectory.rmse_m, plain.trajectory.rmse_m);
}

TEST(MappingScorePool, PoolsMatchedPairsOverLogs) {
  MappingScore a, b;
  a.map.map_vehicles = 10, a.map.matched = 9, a.map.truth_considered = 12,
  a.map.matched_considered = 9;
  b.map.map_vehicles = 30, b.map.matched = 21, b.map.truth_considered = 20,
  b.map.matched_considered = 19;
  EXPECT_DOUBLE_EQ(pooled_precision({a, b}), 30.0 / 40.0);
  EXPECT_DOUBLE_EQ(pooled_recall({a, b}), 28.0 / 32.0);
  EXPECT_DOUBLE_EQ(pooled_precision({}), 1.0);
}

}  // namespace
}  // namespace parkmap
