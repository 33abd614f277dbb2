// parkmap diff: changes between two visits' maps.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/grid_files.h"
#include "core/io/map_json.h"
#include "core/sim/truth.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/core/revisit/revisit_grids.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

MapVehicle vehicle(int id, double x) {
  MapVehicle v;
  v.id = id;
  v.pose = Pose2(x, 0.0, kPi / 2.0);
  v.support = 0.9;
  return v;
}

// A: cars at x = 0, 5, 10; B: the first still there, the second gone, one new at x = 15. Both
// grids saw the whole row free except under their own cars, and the same wall at y = -7.
class DiffCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(test::binary_dir()) /
           ("diff_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    write_visit("A", {vehicle(1, 0), vehicle(2, 5), vehicle(3, 10)});
    write_visit("B", {vehicle(7, 0.1), vehicle(9, 10), vehicle(8, 15)});
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write_visit(const std::string& name, const std::vector<MapVehicle>& vehicles) {
    fs::create_directories(dir_ / name);
    VehicleMap map;
    map.vehicles = vehicles;
    save_map_file(map_path(name), map);
    GridMap g = test::make_grid(0.1, {-5.0, -8.0}, 250, 160, GridMap::kFree);
    for (const auto& v : vehicles) {
      test::fill_rect(g, v.pose.translation() - Eigen::Vector2d(1.0, 2.3),
                      v.pose.translation() + Eigen::Vector2d(1.0, 2.3), GridMap::kUnknown);
    }
    test::fill_rect(g, {-5.0, -7.2}, {20.0, -7.0}, GridMap::kOccupied);  // a wall both saw
    save_grid_files((dir_ / name / "grid.yaml").string(), g);
  }
  std::string map_path(const std::string& name) const {
    return (dir_ / name / "map.json").string();
  }
  std::string out() const { return (dir_ / "changes").string(); }
  fs::path dir_;
};

TEST_F(DiffCli, WritesTheChangesAndPrintsTheCounts) {
  const CliResult r = run_captured({"diff", map_path("A"), map_path("B"), "--out", out()});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out, "unchanged=2 moved=0 left=1 arrived=1 unobserved=0\n");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(file_bytes(out() + "/changes.csv"),
            "change,id_a,id_b,x_m,y_m,theta_rad,confidence\n"
            "unchanged,1,7,0.1,0,1.5707963267948966,0.9\n"
            "left,2,,5,0,1.5707963267948966,0.9\n"
            "unchanged,3,9,10,0,1.5707963267948966,0.9\n"
            "arrived,,8,15,0,1.5707963267948966,0.9\n");
  const auto geo = nlohmann::json::parse(file_bytes(out() + "/changes.geojson"));
  ASSERT_EQ(geo["features"].size(), 4u);
  EXPECT_EQ(geo["features"][1]["properties"]["change"], "left");
  EXPECT_TRUE(geo["features"][1]["properties"]["id_b"].is_null());
  EXPECT_EQ(geo["counts"]["arrived"], 1);
  const std::string svg = file_bytes(out() + "/changes.svg");
  EXPECT_TRUE(contains(svg, "<g id=\"change-1\" class=\"left\">")) << svg.substr(0, 400);
  EXPECT_TRUE(contains(svg, "left 1</text>"));

  const CliResult j =
      run_captured({"diff", map_path("A"), map_path("B"), "--out", out(), "--json"});
  ASSERT_EQ(j.rc, 0) << j.err;
  const auto js = nlohmann::json::parse(j.out);
  EXPECT_EQ(js["counts"]["unchanged"], 2);
  EXPECT_EQ(js["grid_b"], true);
}

TEST_F(DiffCli, ToleranceOptionsChangeTheVerdict) {
  const CliResult r =
      run_captured({"diff", map_path("A"), map_path("B"), "--out", out(), "--unchanged-m", "0.05"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out, "unchanged=1 moved=1 left=1 arrived=1 unobserved=0\n");
  EXPECT_EQ(
      run_captured({"diff", map_path("A"), map_path("B"), "--out", out(), "--clear-view", "0"}).rc,
      1);
}

TEST_F(DiffCli, WithoutBsGridNothingIsLeft) {
  fs::remove(dir_ / "B" / "grid.yaml");
  const CliResult r = run_captured({"diff", map_path("A"), map_path("B"), "--out", out()});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out, "unchanged=2 moved=0 left=0 arrived=1 unobserved=1\n");
  EXPECT_TRUE(contains(r.err, "no occupancy grid " + (dir_ / "B" / "grid.yaml").string())) << r.err;
}

TEST_F(DiffCli, BadInputIsAClearError) {
  // Not a map: a truth file.
  Truth t;
  save_truth_file((dir_ / "truth.json").string(), t);
  CliResult r =
      run_captured({"diff", map_path("A"), (dir_ / "truth.json").string(), "--out", out()});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(contains(r.err, (dir_ / "truth.json").string())) << r.err;
  // An empty map.
  write_visit("E", {});
  r = run_captured({"diff", map_path("A"), map_path("E"), "--out", out()});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(contains(r.err, map_path("E") + ": no vehicles")) << r.err;
  // Another car park: B's grid has a wall (2 m clear of the cars) where A saw free floor.
  GridMap g = load_grid_files((dir_ / "B" / "grid.yaml").string());
  test::fill_rect(g, {-5.0, 6.0}, {20.0, 6.3}, GridMap::kOccupied);
  save_grid_files((dir_ / "B" / "grid.yaml").string(), g);
  r = run_captured({"diff", map_path("A"), map_path("B"), "--out", out()});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(contains(r.err, "do not show one car park")) << r.err;
  EXPECT_FALSE(fs::exists(out() + "/changes.csv"));
  // Usage.
  EXPECT_EQ(run_captured({"diff", map_path("A"), "--out", out()}).rc, 1);
  EXPECT_EQ(run_captured({"diff", map_path("A"), map_path("B")}).rc, 1);
}

// Two simulated visits of the garage (the second with half the cars gone and half the empty
// bays filled): every `left` is a car that left, every `arrived` one that arrived.
TEST(DiffSimulated, LeftAndArrivedAreTrueChanges) {
  const fs::path dir = fs::path(test::binary_dir()) / "diff_test_simulated";
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto p = [&](const char* name) { return (dir / name).string(); };
  for (const Argv& argv :
       {Argv{"simulate", "--preset", "garage", "--seed", "3", "--scans", "1800", "--out",
             p("v1.log"), "--truth", p("t1.json")},
        Argv{"simulate", "--preset", "garage", "--seed", "4", "--scans", "1800", "--out",
             p("v2.log"), "--truth", p("t2.json"), "--revisit-of", p("t1.json"), "--churn", "0.5"},
        Argv{"run", p("v1.log"), "--out", p("A")}, Argv{"run", p("v2.log"), "--out", p("B")},
        Argv{"diff", p("A") + "/map.json", p("B") + "/map.json", "--out", p("D")}}) {
    const CliResult r = run_captured(argv);
    ASSERT_EQ(r.rc, 0) << argv[0] << ": " << r.err;
  }
  const Truth t1 = load_truth_file(p("t1.json")), t2 = load_truth_file(p("t2.json"));
  // The truth vehicle within 1 m of (x, y), -1 when none.
  auto truth_at = [](const Truth& t, double x, double y) {
    for (size_t i = 0; i < t.vehicles.size(); ++i) {
      if ((t.vehicles[i].pose.translation() - Eigen::Vector2d(x, y)).norm() < 1.0) {
        return static_cast<int>(i);
      }
    }
    return -1;
  };
  const auto& left = t2.revisit->left;
  std::vector<int> arrived;
  for (int i : t2.revisit->arrived) arrived.push_back(i);
  std::istringstream csv(file_bytes(p("D") + "/changes.csv"));
  std::string line;
  std::getline(csv, line);
  int lefts = 0, arrivals = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 7u) << line;
    const double x = std::stod(f[3]), y = std::stod(f[4]);
    if (f[0] == "left") {
      ++lefts;
      const int i = truth_at(t1, x, y);
      EXPECT_NE(std::find(left.begin(), left.end(), i), left.end()) << line;
    } else if (f[0] == "arrived") {
      ++arrivals;
      const int i = truth_at(t2, x, y);
      EXPECT_NE(std::find(arrived.begin(), arrived.end(), i), arrived.end()) << line;
    }
  }
  EXPECT_GE(lefts, static_cast<int>(left.size()) / 2);
  EXPECT_GE(arrivals, 1);

  // Another car park's map in place of the revisit: refused, no changes written.
  for (const Argv& argv : {Argv{"simulate", "--preset", "surface-lot", "--seed", "3", "--scans",
                                "1800", "--out", p("s.log"), "--truth", p("s.json")},
                           Argv{"run", p("s.log"), "--out", p("S")}}) {
    ASSERT_EQ(run_captured(argv).rc, 0) << argv[0];
  }
  const CliResult other =
      run_captured({"diff", p("A") + "/map.json", p("S") + "/map.json", "--out", p("X")});
  EXPECT_EQ(other.rc, 2);
  // Little structure in common on short drives: refused as showing nothing in common.
  EXPECT_TRUE(contains(other.err, "one car park in one frame")) << other.err;
  EXPECT_FALSE(fs::exists(p("X") + "/changes.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace parkmap::cli
