#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/carmen_writer.h"
#include "core/io/csv_export.h"
#include "core/io/export_style.h"
#include "core/io/map_extent.h"
#include "core/io/map_json.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

// A folder with run/map.json (two vehicles) and run/trajectory.csv (straight along x, 1 m/s).
class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("parkmap-export-cli-" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "run");
    VehicleMap map;
    MapVehicle a;
    a.id = 1;
    a.pose = Pose2(5.0, 4.1, 0.0);
    MapVehicle b;
    b.id = 2;
    b.pose = Pose2(12.0, -4.0, kPi / 2);
    map.vehicles = {a, b};
    map.source_log = "unit.log";
    save_map_file(map_path(), map);
    std::ofstream t(root_ / "run" / "trajectory.csv");
    t << "t_s,x_m,y_m,theta_rad\n";
    for (int i = 0; i <= 20; ++i) t << i << "," << i << ",0,0\n";
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string map_path() const { return (root_ / "run" / "map.json").string(); }
  fs::path out_dir() const { return root_ / "out"; }

  fs::path root_;
};

TEST_F(ExportCli, WritesEveryFormatByDefault) {
  const CliResult r = run_captured({"export", map_path(), "--out", out_dir().string()});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_NE(r.out.find("exported 2 vehicles, 21 trajectory poses, 0 scan points"),
            std::string::npos)
      << r.out;
  for (const char* f : {"map.json", "vehicles.csv", "map.svg", "map.png", "map.geojson"}) {
    EXPECT_TRUE(fs::exists(out_dir() / f)) << f;
    EXPECT_NE(r.out.find("wrote " + (out_dir() / f).string()), std::string::npos) << f;
  }
  // map.json reads back to the same document; the CSV has a row per vehicle.
  EXPECT_EQ(map_to_json(load_map_file((out_dir() / "map.json").string())),
            map_to_json(load_map_file(map_path())));
  const std::string csv = file_bytes(out_dir() / "vehicles.csv");
  EXPECT_EQ(csv.rfind(std::string(kVehiclesCsvHeader) + "\n1,5,4.1,0,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(file_bytes(out_dir() / "map.svg").find("id=\"trajectory\""), std::string::npos);
  // Extent x [-3, 23], y [-9.25, 8] (vehicles reach y = 5 and -6.25; 3 m margin) at 20 px/m.
  const cv::Mat png = cv::imread((out_dir() / "map.png").string());
  EXPECT_EQ(png.cols, 520);
  EXPECT_EQ(png.rows, 345);
  const auto geo = nlohmann::json::parse(file_bytes(out_dir() / "map.geojson"));
  EXPECT_EQ(geo["features"].size(), 3u);  // two vehicles and the trajectory
  EXPECT_EQ(geo["features"][0]["geometry"]["coordinates"][0][0][0], 7.25);  // local metres
}

TEST_F(ExportCli, SelectedFormatsResolutionAndOrigin) {
  const CliResult r =
      run_captured({"export", map_path(), "--out", out_dir().string(), "--formats", "png,geojson",
                    "--png-px-per-m", "5", "--origin", "48.85,2.35,90"});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_FALSE(fs::exists(out_dir() / "map.json"));
  EXPECT_FALSE(fs::exists(out_dir() / "map.svg"));
  EXPECT_EQ(cv::imread((out_dir() / "map.png").string()).cols, 130);  // 26 m at 5 px/m
  const auto geo = nlohmann::json::parse(file_bytes(out_dir() / "map.geojson"));
  // Heading 90: local x points east. Vehicle 1's first corner (7.25, 3.2) is east and north.
  const auto& p = geo["features"][0]["geometry"]["coordinates"][0][0];
  EXPECT_GT(p[0].get<double>(), 2.35);
  EXPECT_LT(p[0].get<double>(), 2.3502);
  EXPECT_GT(p[1].get<double>(), 48.85);
  EXPECT_LT(p[1].get<double>(), 48.8501);
}

TEST_F(ExportCli, ScanPointsFromALogAlongTheTrajectory) {
  // Every scan sees one return 3 m straight ahead (the side beams are beyond the 30 m maximum
  // range): along the trajectory y = 0, x = t + 3.
  const fs::path log = root_ / "points.log";
  {
    std::ofstream f(log);
    CarmenWriter w(f);
    for (int i = 0; i <= 10; ++i) {
      ScanRecord rec;
      rec.scan.t_s = i;
      rec.scan.angle_min_rad = -kPi / 2;
      rec.scan.angle_increment_rad = kPi / 2;
      rec.scan.ranges_m = {100.0f, 3.0f, 100.0f};
      rec.scan.mark_valid_by_range();
      rec.odometry = Odometry{double(i), Pose2(i, 0, 0)};
      w.write(rec);
    }
  }
  const CliResult r = run_captured({"export", map_path(), "--out", out_dir().string(), "--formats",
                                    "svg", "--scan-points", log.string()});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_NE(r.out.find("11 scan points"), std::string::npos) << r.out;
  const std::string svg = file_bytes(out_dir() / "map.svg");
  const size_t path = svg.find("id=\"scan-points\"");
  ASSERT_NE(path, std::string::npos);
  const size_t d = svg.find(" d=\"", path) + 4;
  const std::string squares = svg.substr(d, svg.find('"', d) - d);
  EXPECT_EQ(std::count(squares.begin(), squares.end(), 'M'), 11) << squares;
  // The first return, (3, 0), is drawn at pixel ((3 + 3) * 10, 8 * 10) as a 1 px square.
  EXPECT_EQ(squares.rfind("M59.50 79.50h1.00", 0), 0u) << squares;
}

TEST_F(ExportCli, ScanPointsNeedATrajectory) {
  fs::remove(root_ / "run" / "trajectory.csv");
  const CliResult r = run_captured({"export", map_path(), "--out", out_dir().string(),
                                    "--scan-points", (root_ / "whatever.log").string()});
  EXPECT_EQ(r.rc, kExitBadInput);
  EXPECT_NE(r.err.find("--scan-points needs the trajectory"), std::string::npos) << r.err;
}

TEST_F(ExportCli, UsageErrors) {
  const std::string out = out_dir().string();
  for (const Argv& argv : {Argv{"export", map_path()}, Argv{"export", "--out", out},
                           Argv{"export", map_path(), "--out", out, "--formats", "json,tiff"},
                           Argv{"export", map_path(), "--out", out, "--origin", "45,5"},
                           Argv{"export", map_path(), "--out", out, "--origin", "95,5,0"},
                           Argv{"export", map_path(), "--out", out, "--png-px-per-m", "0"},
                           Argv{"export", map_path(), "--out", out, "--png-px-per-m", "900"}}) {
    const CliResult r = run_captured(argv);
    EXPECT_EQ(r.rc, kExitUsage) << argv.back() << ": " << r.err;
    EXPECT_NE(r.err.find("Usage: parkmap export"), std::string::npos);
  }
  EXPECT_NE(run_captured({"export", map_path(), "--out", out, "--formats", "json,tiff"})
                .err.find("'tiff'"),
            std::string::npos);
  // 900 px/m would make a 23,400 px wide PNG: refused before anything is written.
  EXPECT_FALSE(fs::exists(out_dir()));
}

TEST_F(ExportCli, BadInputAndIoFailures) {
  const std::string out = out_dir().string();
  CliResult r = run_captured({"export", (root_ / "absent.json").string(), "--out", out});
  EXPECT_EQ(r.rc, kExitIo) << r.err;
  std::ofstream(root_ / "bad.json") << "{\"format\": \"something else\"}";
  r = run_captured({"export", (root_ / "bad.json").string(), "--out", out});
  EXPECT_EQ(r.rc, kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("bad.json"), std::string::npos);
  // A malformed trajectory line is skipped and reported with its line number.
  std::ofstream(root_ / "run" / "trajectory.csv", std::ios::app) << "21,oops\n";
  r = run_captured({"export", map_path(), "--out", out, "--formats", "csv"});
  EXPECT_EQ(r.rc, kExitOk);
  EXPECT_NE(r.err.find("trajectory.csv:23: expected 4 numbers"), std::string::npos) << r.err;
  // The output folder cannot be created under a regular file (even by root).
  std::ofstream(root_ / "file") << "x";
  r = run_captured({"export", map_path(), "--out", (root_ / "file" / "out").string()});
  EXPECT_EQ(r.rc, kExitIo);
  EXPECT_NE(r.err.find((root_ / "file" / "out").string()), std::string::npos) << r.err;
}

TEST_F(ExportCli, AFailedFormatLeavesTheOldFileAndTheOthersAreWritten) {
  fs::create_directories(out_dir());
  // map.svg is a folder: its rename must fail; the old folder stays, the rest is written.
  fs::create_directories(out_dir() / "map.svg" / "keep");
  const CliResult r = run_captured({"export", map_path(), "--out", out_dir().string()});
  EXPECT_EQ(r.rc, kExitIo);
  EXPECT_NE(r.err.find("cannot write " + (out_dir() / "map.svg").string()), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::is_directory(out_dir() / "map.svg" / "keep"));
  EXPECT_TRUE(fs::exists(out_dir() / "map.geojson"));
  for (const auto& e : fs::directory_iterator(out_dir())) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
}

// Splits CSV text into rows of cells (no quoting in our files).
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST_F(ExportCli, TreeMapWritesTreesCsvAndTreeElements) {
  VehicleMap map;
  map.params.pipeline.landmarks = 1;
  map.source_log = "park.log";
  MapTree a;
  a.id = 3;
  a.position = {4.0, 2.5};
  a.diameter_m = 0.5;
  a.cov = 0.01 * Eigen::Matrix2d::Identity();
  a.observations = 7;
  MapTree b = a;
  b.id = 9;
  b.position = {15.0, -3.0};
  b.diameter_m = 0.8;
  map.trees = {a, b};
  save_map_file(map_path(), map);
  const CliResult r = run_captured({"export", map_path(), "--out", out_dir().string()});
  ASSERT_EQ(r.rc, kExitOk) << r.err;
  EXPECT_NE(r.out.find("exported 0 vehicles, 2 trees, 21 trajectory poses"), std::string::npos)
      << r.out;
  for (const char* f :
       {"map.json", "vehicles.csv", "trees.csv", "map.svg", "map.png", "map.geojson"}) {
    EXPECT_NE(r.out.find("wrote " + (out_dir() / f).string()), std::string::npos) << f;
  }
  EXPECT_EQ(load_map_file((out_dir() / "map.json").string()).trees.size(), 2u);
  const auto rows = csv_rows(file_bytes(out_dir() / "trees.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1],
            (std::vector<std::string>{"3", "4", "2.5", "0.5", "0.1", "0.1", "7", "0", "0"}));
  EXPECT_EQ(rows[2][0], "9");
  // Extent x [-3, 23], y [-6.4, 5.75] (the trajectory, tree 9's disc reaches y = -3.4, tree 3's
  // 2.75; 3 m margin): tree 3 at pixel ((4 + 3) * 10, (5.75 - 2.5) * 10) in map.svg.
  const std::string svg = file_bytes(out_dir() / "map.svg");
  EXPECT_NE(svg.find("<circle id=\"tree-3\" cx=\"70.00\" cy=\"32.50\" r=\"2.50\"/>"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find("park.log: 2 trees</title>"), std::string::npos);
  const cv::Mat png = cv::imread((out_dir() / "map.png").string());
  const cv::Vec3b fill(export_style::kTreeFill.b, export_style::kTreeFill.g,
                       export_style::kTreeFill.r);
  EXPECT_EQ(png.at<cv::Vec3b>(65, 140), fill);   // tree 3: ((4 + 3) * 20, (5.75 - 2.5) * 20)
  EXPECT_EQ(png.at<cv::Vec3b>(175, 360), fill);  // tree 9: ((15 + 3) * 20, (5.75 + 3) * 20)
  const auto geo = nlohmann::json::parse(file_bytes(out_dir() / "map.geojson"));
  ASSERT_EQ(geo["features"].size(), 3u);  // two trees and the trajectory
  EXPECT_EQ(geo["features"][1]["geometry"]["coordinates"], nlohmann::json::parse("[15, -3]"));
  EXPECT_EQ(geo["features"][1]["properties"]["kind"], "tree");
}

}  // namespace
}  // namespace parkmap::cli
