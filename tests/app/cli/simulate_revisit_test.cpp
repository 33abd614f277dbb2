// parkmap simulate --revisit-of: a later visit of the same car park.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/sim/truth.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

class SimulateRevisitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::binary_dir() + "/simulate_revisit_test_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const CliResult r = run_captured({"simulate", "--preset", "garage", "--seed", "4", "--scans",
                                      "30", "--out", path("v1.log"), "--truth", path("t1.json")});
    ASSERT_EQ(r.rc, 0) << r.err;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  CliResult revisit(const std::string& churn, const std::string& preset = "garage") const {
    return run_captured({"simulate", "--preset", preset, "--seed", "5", "--scans", "30", "--out",
                         path("v2.log"), "--truth", path("t2.json"), "--revisit-of",
                         path("t1.json"), "--churn", churn, "--churn-seed", "3"});
  }
  std::string dir_;
};

TEST_F(SimulateRevisitCli, ChurnZeroReproducesTheFirstVisitsCars) {
  const CliResult r = revisit("0");
  ASSERT_EQ(r.rc, 0) << r.err;
  const Truth first = load_truth_file(path("t1.json"));
  const Truth again = load_truth_file(path("t2.json"));
  EXPECT_NE(r.out.find("left=0 arrived=0"), std::string::npos) << r.out;
  ASSERT_EQ(again.vehicles.size(), first.vehicles.size());
  for (size_t i = 0; i < first.vehicles.size(); ++i) {
    // truth.json's 0.1 mm, written twice (world -> layout -> world in between).
    EXPECT_NEAR(again.vehicles[i].pose.x, first.vehicles[i].pose.x, 2e-4);
    EXPECT_NEAR(again.vehicles[i].pose.y, first.vehicles[i].pose.y, 2e-4);
    EXPECT_NEAR(again.vehicles[i].length_m, first.vehicles[i].length_m, 2e-4);
  }
  ASSERT_TRUE(again.revisit.has_value());
  EXPECT_EQ(again.revisit->stayed.size(), first.vehicles.size());
  EXPECT_EQ(again.revisit->of, path("t1.json"));
  // The same frame: both trajectories start at the origin and follow the same drive.
  ASSERT_EQ(again.trajectory.size(), first.trajectory.size());
  EXPECT_NEAR(again.trajectory.back().pose.x, first.trajectory.back().pose.x, 1e-6);
  EXPECT_NEAR(again.trajectory.back().pose.y, first.trajectory.back().pose.y, 1e-6);
}

TEST_F(SimulateRevisitCli, ChurnOneSwapsEveryCar) {
  const CliResult r = revisit("1");
  ASSERT_EQ(r.rc, 0) << r.err;
  const Truth first = load_truth_file(path("t1.json"));
  const Truth again = load_truth_file(path("t2.json"));
  int empty = 0;
  for (const auto& b : first.bays) empty += b.vehicle < 0 ? 1 : 0;
  EXPECT_EQ(again.revisit->left.size(), first.vehicles.size());
  EXPECT_TRUE(again.revisit->stayed.empty());
  EXPECT_EQ(static_cast<int>(again.vehicles.size()), empty);
  EXPECT_EQ(static_cast<int>(again.revisit->arrived.size()), empty);
  for (const auto& a : again.vehicles) {
    for (const auto& f : first.vehicles) {
      EXPECT_GT((a.pose.translation() - f.pose.translation()).norm(), 1.0);
    }
  }
}

TEST_F(SimulateRevisitCli, RefusesAnotherLayoutsTruthAndChurnWithoutRevisit) {
  const CliResult other = revisit("0.3", "surface-lot");
  EXPECT_EQ(other.rc, 2);
  EXPECT_NE(other.err.find(path("t1.json")), std::string::npos) << other.err;
  const CliResult usage = run_captured({"simulate", "--preset", "garage", "--out", path("x.log"),
                                        "--truth", path("x.json"), "--churn", "0.3"});
  EXPECT_EQ(usage.rc, 1);
  EXPECT_NE(usage.err.find("--revisit-of"), std::string::npos) << usage.err;
  EXPECT_EQ(revisit("1.5").rc, 1);
}

}  // namespace
}  // namespace parkmap::cli
