// parkmap bays: rows and bays from maps.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/io/grid_files.h"
#include "core/io/map_json.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/core/revisit/revisit_grids.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// A row of perpendicular cars at x = 0, 2.5, 5, 10 (a gap at 7.5) along y = 0.
class BaysCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::binary_dir()) /
           ("bays_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "A");
    VehicleMap map;
    int id = 1;
    for (double x : {0.0, 2.5, 5.0, 10.0}) {
      MapVehicle v;
      v.id = id++;
      v.pose = Pose2(x, 0.0, kPi / 2.0);
      map.vehicles.push_back(v);
    }
    save_map_file(map_path(), map);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string map_path() const { return (dir_ / "A" / "map.json").string(); }
  std::string out() const { return (dir_ / "bays").string(); }
  fs::path dir_;
};

TEST_F(BaysCli, WritesTheBaysAndPrintsTheCountsPerRow) {
  GridMap g = test::make_grid(0.1, {-5.0, -5.0}, 200, 100, GridMap::kFree);
  save_grid_files((dir_ / "A" / "grid.yaml").string(), g);
  const CliResult r = run_captured({"bays", map_path(), "--out", out()});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out,
            "row 0: occupied=4 free=1 unknown=0 pitch_m=2.50\n"
            "bays=5 occupied=4 free=1 unknown=0 rows=1 lone=0\n");
  EXPECT_EQ(r.err, "");
  const std::string csv = file_bytes(out() + "/bays.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "bay,row,x_m,y_m,theta_rad,length_m,width_m,occupied,vehicle_id");
  EXPECT_TRUE(contains(csv, "\n3,0,7.5")) << csv;
  EXPECT_TRUE(contains(csv, ",0,\n")) << csv;  // the free bay: occupied 0, no vehicle
  EXPECT_TRUE(contains(csv, ",1,4\n")) << csv;
  const auto geo = nlohmann::json::parse(file_bytes(out() + "/bays.geojson"));
  ASSERT_EQ(geo["features"].size(), 5u);
  EXPECT_EQ(geo["features"][3]["properties"]["state"], "free");
  EXPECT_TRUE(geo["features"][3]["properties"]["vehicle_id"].is_null());
  EXPECT_EQ(geo["rows"][0]["free"], 1);

  const CliResult j = run_captured({"bays", map_path(), "--out", out(), "--json"});
  ASSERT_EQ(j.rc, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["totals"]["free"], 1);
}

TEST_F(BaysCli, AGapTheGridDidNotSeeIsNoBayAndAMissingGridIsSaid) {
  GridMap g = test::make_grid(0.1, {-5.0, -5.0}, 200, 100, GridMap::kFree);
  test::fill_rect(g, {6.0, -3.0}, {9.0, 3.0}, GridMap::kUnknown);
  save_grid_files((dir_ / "A" / "grid.yaml").string(), g);
  CliResult r = run_captured({"bays", map_path(), "--out", out()});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "bays=4 occupied=4 free=0")) << r.out;
  fs::remove(dir_ / "A" / "grid.yaml");
  r = run_captured({"bays", map_path(), "--out", out()});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(contains(r.err, "no occupancy grid beside " + map_path())) << r.err;
  EXPECT_TRUE(contains(r.out, "bays=5 occupied=4 free=1")) << r.out;
}

TEST_F(BaysCli, BadInputIsAClearError) {
  EXPECT_EQ(run_captured({"bays", "--out", out()}).rc, 1);
  EXPECT_EQ(run_captured({"bays", map_path()}).rc, 1);
  const CliResult missing = run_captured({"bays", (dir_ / "nope.json").string(), "--out", out()});
  EXPECT_NE(missing.rc, 0);
  EXPECT_TRUE(contains(missing.err, (dir_ / "nope.json").string())) << missing.err;
  fs::create_directories(dir_ / "E");
  save_map_file((dir_ / "E" / "map.json").string(), VehicleMap{});
  const CliResult empty =
      run_captured({"bays", (dir_ / "E" / "map.json").string(), "--out", out()});
  EXPECT_EQ(empty.rc, 2);
  EXPECT_TRUE(contains(empty.err, "no vehicles")) << empty.err;
}

}  // namespace
}  // namespace parkmap::cli
