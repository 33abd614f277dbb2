// The occupancy grid of `parkmap run` and `parkmap export` (issue 18 part 4): run writes
// grid.png + grid.yaml along its final trajectory (the log read again), export writes and draws
// it, and a missing or malformed grid is an error naming the file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/grid_files.h"
#include "core/io/map_json.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

class GridCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(test::binary_dir()) / ("grid_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(run_captured({"simulate", "--preset", "street", "--seed", "4", "--scans", "300",
                            "--out", log(), "--truth", (dir_ / "s.truth.json").string()})
                  .rc,
              kExitOk);
    const CliResult r =
        run_captured({"run", log(), "--out", (dir_ / "run").string(), "--particles", "30"});
    ASSERT_EQ(r.rc, kExitOk) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string log() { return (dir_ / "s.log.gz").string(); }
  static fs::path run_dir() { return dir_ / "run"; }
  static fs::path dir_;
};
fs::path GridCli::dir_;

TEST_F(GridCli, RunWritesAGridOfTheStreetAlongItsTrajectory) {
  const GridMap g = load_grid_files((run_dir() / "grid.yaml").string());
  EXPECT_DOUBLE_EQ(g.resolution_m, 0.05);
  // The street preset: some tens of metres of kerbs and cars, seen up to 25 m away.
  EXPECT_GT(g.cols(), 200);
  EXPECT_GT(g.rows(), 200);
  EXPECT_LT(g.cols(), 3000);
  EXPECT_LT(g.rows(), 3000);
  EXPECT_GT(g.count(GridMap::kOccupied), 100);
  EXPECT_GT(g.count(GridMap::kFree), 10 * g.count(GridMap::kOccupied));
  // The robot drove through free space.
  const auto map = load_map_file((run_dir() / "map.json").string());
  std::ifstream t(run_dir() / "trajectory.csv");
  std::string line;
  std::getline(t, line);
  int poses = 0, free = 0;
  while (std::getline(t, line)) {
    double ts = 0, x = 0, y = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &ts, &x, &y), 3);
    ++poses;
    free += g.at({x, y}) == GridMap::kFree ? 1 : 0;
  }
  EXPECT_EQ(poses, 300);
  EXPECT_GE(free, 0.9 * poses);
  // The cars are not structure: nothing occupied at their centres or along their axes.
  ASSERT_FALSE(map.vehicles.empty());
  for (const MapVehicle& v : map.vehicles) {
    for (double along = -2.0; along <= 2.0; along += 0.1)
      EXPECT_NE(g.at(v.pose.transform({along, 0.0})), GridMap::kOccupied) << v.id;
  }
  const auto stats = nlohmann::json::parse(file_bytes(run_dir() / "stats.json"));
  EXPECT_EQ(stats.at("grid").at("from").get<std::string>(), "log");
  EXPECT_EQ(stats.at("grid").at("cols").get<int>(), g.cols());
}

TEST_F(GridCli, GridEnabledOffWritesNone) {
  std::ofstream(dir_ / "no_grid.json") << R"({"grid": {"enabled": false}})";
  const fs::path b = dir_ / "no_grid";
  const CliResult r = run_captured({"run", log(), "--out", b.string(), "--particles", "30",
                                    "--params", (dir_ / "no_grid.json").string()});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_FALSE(fs::exists(b / "grid.yaml"));
  EXPECT_FALSE(fs::exists(b / "grid.png"));
  EXPECT_TRUE(fs::exists(b / "map.json"));
  EXPECT_FALSE(nlohmann::json::parse(file_bytes(b / "stats.json")).contains("grid"));
}

TEST_F(GridCli, ExportWritesAndDrawsTheGridBesideTheMap) {
  const fs::path out = dir_ / "export";
  const CliResult r =
      run_captured({"export", (run_dir() / "map.json").string(), "--out", out.string()});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_NE(r.out.find("wrote " + (out / "grid.png").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + (out / "grid.yaml").string()), std::string::npos) << r.out;
  EXPECT_EQ(file_bytes(out / "grid.png"), file_bytes(run_dir() / "grid.png"));
  EXPECT_EQ(file_bytes(out / "grid.yaml"), file_bytes(run_dir() / "grid.yaml"));
  EXPECT_NE(file_bytes(out / "map.svg").find("<image id=\"grid\""), std::string::npos);

  const fs::path plain = dir_ / "export_plain";
  ASSERT_EQ(run_captured(
                {"export", (run_dir() / "map.json").string(), "--out", plain.string(), "--no-grid"})
                .rc,
            kExitOk);
  EXPECT_FALSE(fs::exists(plain / "grid.yaml"));
  EXPECT_EQ(file_bytes(plain / "map.svg").find("<image id=\"grid\""), std::string::npos);
}

TEST_F(GridCli, ExportBuildsTheGridFromTheLog) {
  const fs::path out = dir_ / "export_log";
  const CliResult r = run_captured({"export", (run_dir() / "map.json").string(), "--out",
                                    out.string(), "--formats", "grid,png", "--log", log()});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  const GridMap g = load_grid_files((out / "grid.yaml").string());
  const GridMap from_run = load_grid_files((run_dir() / "grid.yaml").string());
  // The same log along the same trajectory with the same params: the same grid.
  EXPECT_EQ(g.image.size(), from_run.image.size());
  EXPECT_EQ(cv::countNonZero(g.image != from_run.image), 0);
  EXPECT_EQ(g.origin_m, from_run.origin_m);
  EXPECT_TRUE(fs::exists(out / "map.png"));
  EXPECT_FALSE(fs::exists(out / "map.json"));
}

TEST_F(GridCli, AMissingOrMalformedGridIsAnErrorNamingTheFile) {
  const fs::path bare = dir_ / "bare";
  fs::create_directories(bare);
  fs::copy_file(run_dir() / "map.json", bare / "map.json", fs::copy_options::overwrite_existing);
  CliResult r = run_captured({"export", (bare / "map.json").string(), "--out",
                              (dir_ / "x").string(), "--formats", "grid"});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_NE(r.err.find("no " + (bare / "grid.yaml").string()), std::string::npos) << r.err;
  // Without a grid the default formats still export.
  EXPECT_EQ(
      run_captured({"export", (bare / "map.json").string(), "--out", (dir_ / "x").string()}).rc,
      kExitOk);

  std::ofstream(bare / "grid.yaml") << "image: grid.png\nresolution: 5cm\norigin: [0, 0, 0]\n";
  r = run_captured(
      {"export", (bare / "map.json").string(), "--out", (dir_ / "y").string(), "--formats", "svg"});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_NE(r.err.find((bare / "grid.yaml").string() + ":2: resolution"), std::string::npos)
      << r.err;
  // Formats that draw no grid do not read it.
  EXPECT_EQ(run_captured({"export", (bare / "map.json").string(), "--out", (dir_ / "y").string(),
                          "--formats", "csv"})
                .rc,
            kExitOk);

  std::ofstream(bare / "grid.yaml") << "image: grid.png\nresolution: 0.05\norigin: [0, 0, 0]\n";
  r = run_captured({"export", (bare / "map.json").string(), "--out", (dir_ / "z").string()});
  EXPECT_NE(r.rc, kExitOk);
  EXPECT_NE(r.err.find((bare / "grid.png").string()), std::string::npos) << r.err;
}

}  // namespace
}  // namespace parkmap::cli
