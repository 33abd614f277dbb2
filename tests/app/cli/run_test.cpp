// `parkmap run` and `parkmap eval` on a short simulated log: the outputs are well-formed
// (map.json readable by core/io/map_json, CSV headers per DESIGN.md, stats.json fields), the
// same seed gives byte-identical outputs, and eval prints the figures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/map_json.h"
#include "core/io/trajectory_csv.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

int run(const Argv& argv, std::string* out_text = nullptr, std::string* err_text = nullptr) {
  std::ostringstream out, err;
  const int rc = run_cli(argv, out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return rc;
}

std::string first_line(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

class RunCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each test in its own process, in parallel.
    dir_ = fs::path(test::binary_dir()) / ("run_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(run({"simulate", "--preset", "street", "--seed", "4", "--scans", "400", "--out",
                   log(), "--truth", truth()}),
              kExitOk);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string log() { return (dir_ / "s.log.gz").string(); }
  static std::string truth() { return (dir_ / "s.truth.json").string(); }
  static fs::path dir_;
};
fs::path RunCommand::dir_;

TEST_F(RunCommand, WritesAMapTrajectoriesAndStatsThatAreWellFormed) {
  const fs::path out = dir_ / "a";
  std::string text, err;
  ASSERT_EQ(
      run({"run", log(), "--out", out.string(), "--particles", "40", "--seed", "3"}, &text, &err),
      kExitOk)
      << err;
  EXPECT_NE(text.find("400 scans"), std::string::npos) << text;
  EXPECT_TRUE(err.find('\r') == std::string::npos) << "no progress bar when stderr is no terminal";

  const VehicleMap map = load_map_file((out / "map.json").string());
  EXPECT_FALSE(map.vehicles.empty());
  EXPECT_EQ(map.source_scans, 400);
  EXPECT_EQ(map.params.slam.particles, 40);
  EXPECT_EQ(map.params.slam.seed, 3);

  for (const char* name : {"trajectory.csv", "trajectory_best.csv", "trajectory_odom.csv"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(first_line(out / name), "t_s,x_m,y_m,theta_rad");
    ReadStats stats;
    const Trajectory t = load_trajectory_csv((out / name).string(), &stats);
    EXPECT_EQ(stats.skipped, 0);
    EXPECT_EQ(t.size(), 400u);
  }

  const auto stats = nlohmann::json::parse(file_bytes(out / "stats.json"));
  EXPECT_EQ(stats.at("scans").get<int>(), 400);
  EXPECT_EQ(stats.at("particles").get<int>(), 40);
  EXPECT_EQ(stats.at("seed").get<int>(), 3);
  EXPECT_GT(stats.at("scans_per_second").get<double>(), 0.0);
  for (const char* stage : {"detect", "slam", "total"}) {
    const auto& s = stats.at("stage_ms").at(stage);
    EXPECT_GE(s.at("p95").get<double>(), s.at("median").get<double>()) << stage;
    EXPECT_GE(s.at("mean").get<double>(), 0.0) << stage;
  }
  EXPECT_GT(stats.at("neff").at("mean").get<double>(), 0.0);
  EXPECT_LE(stats.at("neff").at("mean").get<double>(), 40.0);
  EXPECT_EQ(stats.at("map_vehicles").get<size_t>(), map.vehicles.size());
  EXPECT_GT(stats.at("landmarks").at("best_particle_max").get<int>(), 0);
}

TEST_F(RunCommand, TheSameSeedGivesTheSameOutputs) {
  const fs::path a = dir_ / "same1", b = dir_ / "same2", c = dir_ / "other";
  ASSERT_EQ(run({"run", log(), "--out", a.string(), "--particles", "30", "--seed", "7"}), kExitOk);
  ASSERT_EQ(run({"run", log(), "--out", b.string(), "--particles", "30", "--seed", "7"}), kExitOk);
  ASSERT_EQ(run({"run", log(), "--out", c.string(), "--particles", "30", "--seed", "8"}), kExitOk);
  for (const char* name : {"map.json", "trajectory.csv", "trajectory_best.csv", "closures.csv"}) {
    EXPECT_EQ(file_bytes(a / name), file_bytes(b / name)) << name;
  }
  EXPECT_NE(file_bytes(a / "trajectory.csv"), file_bytes(c / "trajectory.csv"));
}

TEST_F(RunCommand, EvalPrintsMapAndTrajectoryFigures) {
  const fs::path out = dir_ / "e";
  ASSERT_EQ(run({"run", log(), "--out", out.string(), "--particles", "40"}), kExitOk);
  std::string text, err;
  ASSERT_EQ(run({"eval", out.string(), truth(), "--log", log()}, &text, &err), kExitOk) << err;
  for (const char* figure : {"precision=", "recall=", "centre_rmse_m=", "axis_err_deg=", "rmse_m=",
                             "odometry_rmse_m=", "improvement="}) {
    EXPECT_NE(text.find(figure), std::string::npos) << figure << " in\n" << text;
  }
  ASSERT_EQ(run({"eval", out.string(), truth(), "--json"}, &text), kExitOk);
  const auto j = nlohmann::json::parse(text);
  EXPECT_TRUE(j.contains("map")) << text;
}

TEST_F(RunCommand, BadArgumentsAreUsageErrorsAndAMissingLogIsAnInputError) {
  std::string err;
  EXPECT_EQ(run({"run", log()}, nullptr, &err), kExitUsage);
  EXPECT_EQ(run({"run", log(), "--out", (dir_ / "x").string(), "--particles", "0"}, nullptr, &err),
            kExitUsage);
  EXPECT_NE(err.find("--particles"), std::string::npos) << err;
  const int rc =
      run({"run", (dir_ / "missing.log").string(), "--out", (dir_ / "y").string()}, nullptr, &err);
  EXPECT_TRUE(rc == kExitBadInput || rc == kExitIo) << rc;
  EXPECT_NE(err.find("missing.log"), std::string::npos) << err;
}

}  // namespace
}  // namespace parkmap::cli
