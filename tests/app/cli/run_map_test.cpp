// parkmap run --map (issue 20 item 1): a revisit localised in the first run's saved map.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "core/io/trajectory_csv.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

class RunMapCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = test::binary_dir() + "/run_map_test-" + std::to_string(::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(run_captured({"simulate", "--preset", "garage", "--seed", "1", "--scans", "400",
                            "--out", p("v1.log"), "--truth", p("v1.truth.json")})
                  .rc,
              kExitOk);
    ASSERT_EQ(run_captured({"simulate", "--preset", "garage", "--seed", "2", "--scans", "400",
                            "--revisit-of", p("v1.truth.json"), "--churn", "0.3", "--out",
                            p("v2.log"), "--truth", p("v2.truth.json")})
                  .rc,
              kExitOk);
    ASSERT_EQ(run_captured({"run", p("v1.log"), "--out", p("r1")}).rc, kExitOk);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string p(const std::string& name) { return dir_ + "/" + name; }
  static nlohmann::json stats(const std::string& out) {
    return nlohmann::json::parse(file_bytes(p(out) + "/stats.json"));
  }
  // Position RMSE of two runs' trajectories scan by scan (the visits share the schedule).
  static double rmse(const std::string& a, const std::string& b) {
    const Trajectory ta = load_trajectory_csv(p(a) + "/trajectory.csv");
    const Trajectory tb = load_trajectory_csv(p(b) + "/trajectory.csv");
    EXPECT_EQ(ta.size(), tb.size());
    double s = 0.0;
    for (size_t i = 0; i < ta.size() && i < tb.size(); ++i)
      s += (ta[i].pose.translation() - tb[i].pose.translation()).squaredNorm();
    return std::sqrt(s / double(std::max<size_t>(1, ta.size())));
  }
  static inline std::string dir_;
};

TEST_F(RunMapCli, TheRevisitComesOutInTheSavedFrame) {
  EXPECT_FALSE(file_bytes(p("r1/structure.csv")).empty());
  const CliResult r =
      run_captured({"run", p("v2.log"), "--map", p("r1/map.json"), "--out", p("r2")});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  const auto s = stats("r2").at("saved_map");
  EXPECT_GT(s.at("localised").get<int>(), 0.8 * s.at("steps").get<int>()) << s.dump();
  EXPECT_FALSE(s.at("relocalised").get<bool>());
  EXPECT_LT(rmse("r2", "r1"), 0.05);
  // The saved map is only read.
  EXPECT_FALSE(fs::exists(p("r1/structure.csv.part")));
}

TEST_F(RunMapCli, AnUnknownStartIsFoundAndReported) {
  const CliResult r = run_captured({"run", p("v2.log"), "--map", p("r1/map.json"), "--initial-pose",
                                    "unknown", "--out", p("ru")});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  const auto s = stats("ru").at("saved_map");
  EXPECT_TRUE(s.at("relocalised").get<bool>());
  const auto t = s.at("transform");
  EXPECT_NEAR(t[0].get<double>(), 0.0, 0.1);
  EXPECT_NEAR(t[1].get<double>(), 0.0, 0.1);
  EXPECT_NEAR(t[2].get<double>(), 0.0, 0.02);
  EXPECT_LT(rmse("ru", "r1"), 0.06);
}

// Without structure.csv the saved map's grid is used (its occupied cells).
TEST_F(RunMapCli, TheGridStandsInForAMissingStructureFile) {
  fs::create_directories(p("grid-only"));
  for (const char* f : {"map.json", "grid.yaml", "grid.png"})
    fs::copy_file(p("r1/") + f, p("grid-only/") + f, fs::copy_options::overwrite_existing);
  const CliResult r =
      run_captured({"run", p("v2.log"), "--map", p("grid-only/map.json"), "--out", p("rg")});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_GT(stats("rg").at("saved_map").at("steps").get<int>(), 0);
}

TEST_F(RunMapCli, BadSavedMapsAndPosesAreRefused) {
  auto rc = [&](const Argv& a) { return run_captured(a); };
  const std::string v2 = p("v2.log");
  EXPECT_EQ(rc({"run", v2, "--initial-pose", "1,2,0", "--out", p("x")}).rc, kExitUsage);
  EXPECT_EQ(rc({"run", v2, "--map", p("r1/map.json"), "--initial-pose", "1,2", "--out", p("x")}).rc,
            kExitUsage);
  const CliResult not_a_map = rc({"run", v2, "--map", p("v1.truth.json"), "--out", p("x")});
  EXPECT_EQ(not_a_map.rc, kExitBadInput);
  EXPECT_NE(not_a_map.err.find("v1.truth.json"), std::string::npos) << not_a_map.err;
  fs::create_directories(p("bare"));
  fs::copy_file(p("r1/map.json"), p("bare/map.json"), fs::copy_options::overwrite_existing);
  const CliResult bare = rc({"run", v2, "--map", p("bare/map.json"), "--out", p("x")});
  EXPECT_EQ(bare.rc, kExitBadInput);
  EXPECT_NE(bare.err.find("structure.csv"), std::string::npos) << bare.err;
  EXPECT_FALSE(fs::exists(p("x/map.json")));
}

}  // namespace
}  // namespace parkmap::cli
