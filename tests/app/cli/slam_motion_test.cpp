// slam.motion (issue 17) through `parkmap run`: the odometry model reproduces the outputs of
// the code before scan matching existed byte for byte (golden files made by that build on the
// same simulated log), laser only (--ignore-odometry) scan matching tracks the truth far better
// than the random walk, fused beats the odometry alone, and stats.json counts the matches.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/trajectory_csv.h"
#include "core/mapping/trajectory_ate.h"
#include "core/sim/truth.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

int run(const Argv& argv, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int rc = run_cli(argv, out, err);
  if (err_text) *err_text = err.str();
  return rc;
}

class SlamMotion : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(test::binary_dir()) / ("slam_motion_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The log the golden files were made from (tests/app/cli/golden).
    ASSERT_EQ(run({"simulate", "--preset", "street", "--seed", "3", "--scans", "300", "--out",
                   log(), "--truth", truth()}),
              kExitOk);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string log() { return (dir_ / "s.log.gz").string(); }
  static std::string truth() { return (dir_ / "s.truth.json").string(); }
  static fs::path out(const std::string& name) { return dir_ / name; }
  // Trajectory RMSE of a run against the simulator's truth (no fit: same frame).
  static double rmse(const fs::path& run_dir) {
    const Trajectory t = load_trajectory_csv((run_dir / "trajectory.csv").string());
    const Truth tr = load_truth_file(truth());
    double sq = 0.0;
    const auto pairs = match_by_time(t, tr.trajectory, 1e-6);
    for (const auto& p : pairs)
      sq += (p.estimate.translation() - p.reference.translation()).squaredNorm();
    return pairs.empty() ? 1e9 : std::sqrt(sq / static_cast<double>(pairs.size()));
  }
  static fs::path dir_;
};
fs::path SlamMotion::dir_;

// The paper's method one setting away: golden/papers_method.json turns off the structure checks
// (issue 19) and the refinement (whose solver became the Ceres pose graph, issue 18). The
// golden files were made by the build before that change (5e43de5) with these settings.
TEST_F(SlamMotion, OdometryMotionReproducesThePreviousOutputsByteForByte) {
  const fs::path o = out("odometry");
  const fs::path golden = fs::path(test::source_dir()) / "tests/app/cli/golden";
  ASSERT_EQ(run({"run", log(), "--motion", "odometry", "--params",
                 (golden / "papers_method.json").string(), "--out", o.string()}),
            kExitOk);
  EXPECT_EQ(file_bytes(o / "trajectory.csv"),
            file_bytes(golden / "motion_odometry_trajectory.csv"));
  const auto map = nlohmann::json::parse(file_bytes(o / "map.json"));
  const auto vehicles = nlohmann::json::parse(file_bytes(golden / "motion_odometry_vehicles.json"));
  // Every field the golden file has, unchanged; map.json has gained fields since (a vehicle's
  // size estimate and class, issue 19), which the paper's method leaves at the model's.
  ASSERT_EQ(map.at("vehicles").size(), vehicles.size());
  for (size_t i = 0; i < vehicles.size(); ++i) {
    for (const auto& [key, value] : vehicles[i].items())
      EXPECT_EQ(map.at("vehicles")[i].at(key), value) << "vehicle " << i << " " << key;
    EXPECT_EQ(map.at("vehicles")[i].at("class"), "unknown");
  }
  const auto stats = nlohmann::json::parse(file_bytes(o / "stats.json"));
  EXPECT_EQ(stats.at("scan_matching").at("matches"), 0);
}

TEST_F(SlamMotion, LaserOnlyScanMatchingTracksFarBetterThanTheRandomWalk) {
  const fs::path walk = out("walk"), laser = out("laser");
  ASSERT_EQ(
      run({"run", log(), "--ignore-odometry", "--motion", "odometry", "--out", walk.string()}),
      kExitOk);
  ASSERT_EQ(run({"run", log(), "--ignore-odometry", "--out", laser.string()}), kExitOk);
  const double e_walk = rmse(walk), e_laser = rmse(laser);
  EXPECT_LT(e_laser, 0.3) << "random walk " << e_walk;
  EXPECT_LT(e_laser, 0.5 * e_walk);
  const auto stats = nlohmann::json::parse(file_bytes(laser / "stats.json")).at("scan_matching");
  EXPECT_EQ(stats.at("matches"), 300);  // laser only: every scan
  EXPECT_GT(stats.at("used").get<int>(), 280);
  EXPECT_GE(stats.at("rejected").at("empty_submap").get<int>(), 1);  // the first scan
  EXPECT_GT(stats.at("mean_score").get<double>(), 0.5);
  EXPECT_GT(stats.at("ms").at("median").get<double>(), 0.0);
}

// The filter's own paths (the refinement off: with it both end within 0.1 mm of each other).
TEST_F(SlamMotion, FusedBeatsTheOdometryAlone) {
  const fs::path odo = out("odo"), fused = out("fused");
  const std::string filter_only = (dir_ / "filter_only.json").string();
  std::ofstream(filter_only) << R"({"mapping": {"refine_passes": 0}})";
  ASSERT_EQ(
      run({"run", log(), "--motion", "odometry", "--params", filter_only, "--out", odo.string()}),
      kExitOk);
  ASSERT_EQ(
      run({"run", log(), "--motion", "fused", "--params", filter_only, "--out", fused.string()}),
      kExitOk);
  EXPECT_LT(rmse(fused), rmse(odo));
  const auto stats = nlohmann::json::parse(file_bytes(fused / "stats.json")).at("scan_matching");
  EXPECT_GT(stats.at("matches").get<int>(), 10);  // at update steps only
  EXPECT_LT(stats.at("matches").get<int>(), 300);
}

// The default (auto) runs the paper's motion where the log has odometry: the same bytes as
// --motion odometry.
TEST_F(SlamMotion, TheDefaultIsThePapersMotionWhereTheLogHasOdometry) {
  const fs::path o = out("default"), odometry = out("default_odometry");
  ASSERT_EQ(run({"run", log(), "--out", o.string()}), kExitOk);
  ASSERT_EQ(run({"run", log(), "--motion", "odometry", "--out", odometry.string()}), kExitOk);
  EXPECT_EQ(file_bytes(o / "trajectory.csv"), file_bytes(odometry / "trajectory.csv"));
  const auto stats = nlohmann::json::parse(file_bytes(o / "stats.json")).at("scan_matching");
  EXPECT_EQ(stats.at("matches"), 0);
}

TEST_F(SlamMotion, UnknownMotionIsAUsageError) {
  std::string err;
  EXPECT_EQ(run({"run", log(), "--motion", "wheels", "--out", out("bad").string()}, &err),
            kExitUsage);
  EXPECT_NE(err.find("--motion"), std::string::npos);
}

}  // namespace
}  // namespace parkmap::cli
