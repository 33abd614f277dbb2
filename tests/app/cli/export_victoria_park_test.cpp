// End to end on real data (issue 10): `parkmap run` maps tree trunks on a cut of Victoria Park,
// then `parkmap export` writes every format; each file is read back and compared with the trees
// of the run's map.json.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/geometry/geodetic.h"
#include "core/io/csv_export.h"
#include "core/io/export_style.h"
#include "core/io/grid_drawing.h"
#include "core/io/grid_files.h"
#include "core/io/map_extent.h"
#include "core/io/map_json.h"
#include "core/io/trajectory_csv.h"
#include "tests/app/cli/cli_test_helpers.h"
#include "tests/core/io/png_export_colours.h"
#include "tests/test_paths.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

int run(const Argv& argv, std::string* text) {
  std::ostringstream out, err;
  const int rc = run_cli(argv, out, err);
  *text = out.str() + err.str();
  return rc;
}

// Victoria Park, Sydney (the park's position; the log's GPS is in local metres).
const GeoOrigin kOrigin{-33.8863, 151.1950, 0.0};

class ExportVictoriaPark : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("parkmap-export-vp-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // The first 600 scans (about 130 s of the drive); the source suggests trees.
    const std::string log = test::data_file("victoria_park/victoria_park_ascii.zip");
    if (!fs::exists(log)) return;  // SetUp skips (or fails) each test, naming the file
    std::string text;
    rc_ = run({"run", log, "--max-scans", "600", "--out", (dir_ / "run").string()}, &text);
    log_ = text;
    if (rc_ != kExitOk) return;
    rc_ = run({"export", (dir_ / "run" / "map.json").string(), "--out", (dir_ / "out").string(),
               "--origin", "-33.8863,151.1950,0"},
              &text);
    log_ += text;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  void SetUp() override {
    PARKMAP_REAL_DATA(log, "victoria_park/victoria_park_ascii.zip");
    ASSERT_EQ(rc_, kExitOk) << log_;
    map_ = load_map_file((dir_ / "run" / "map.json").string());
    map_.trajectory = load_trajectory_csv((dir_ / "run" / "trajectory.csv").string());
    ASSERT_GT(map_.trees.size(), 10u) << log_;
  }

  static fs::path dir_;
  static int rc_;
  static std::string log_;
  VehicleMap map_;
};
fs::path ExportVictoriaPark::dir_;
int ExportVictoriaPark::rc_ = -1;
std::string ExportVictoriaPark::log_;

TEST_F(ExportVictoriaPark, EveryFormatIsWritten) {
  for (const char* f :
       {"map.json", "vehicles.csv", "trees.csv", "map.svg", "map.png", "map.geojson"}) {
    EXPECT_NE(log_.find("wrote " + (dir_ / "out" / f).string()), std::string::npos) << f;
  }
  EXPECT_NE(log_.find("exported 0 vehicles, " + std::to_string(map_.trees.size()) + " trees"),
            std::string::npos)
      << log_;
  EXPECT_EQ(map_to_json(load_map_file((dir_ / "out" / "map.json").string())),
            map_to_json(load_map_file((dir_ / "run" / "map.json").string())));
}

TEST_F(ExportVictoriaPark, TreesCsvRowsAreTheTrees) {
  std::istringstream in(file_bytes(dir_ / "out" / "trees.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, kTreesCsvHeader);
  for (const MapTree& t : map_.trees) {
    ASSERT_TRUE(std::getline(in, line));
    std::vector<double> c;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) c.push_back(std::stod(cell));
    ASSERT_EQ(c.size(), 9u) << line;
    EXPECT_EQ(c[0], t.id);
    EXPECT_EQ(c[1], t.position.x());
    EXPECT_EQ(c[2], t.position.y());
    EXPECT_EQ(c[3], t.diameter_m);
    EXPECT_EQ(c[4], std::sqrt(t.cov(0, 0)));
    EXPECT_EQ(c[5], std::sqrt(t.cov(1, 1)));
    EXPECT_EQ(c[6], t.observations);
    EXPECT_EQ(c[7], t.first_seen_s);
    EXPECT_EQ(c[8], t.last_seen_s);
  }
  EXPECT_FALSE(std::getline(in, line)) << line;
}

TEST_F(ExportVictoriaPark, SvgHasACircleAtEveryTreesPixel) {
  const std::string svg = file_bytes(dir_ / "out" / "map.svg");
  const PixelMapping px{map_extent(map_, {}, 3.0), 10.0};  // the default SVG scale
  size_t circles = 0;
  for (size_t at = svg.find("<circle "); at != std::string::npos;
       at = svg.find("<circle ", at + 1)) {
    ++circles;
  }
  EXPECT_EQ(circles, map_.trees.size());
  auto attr = [&](size_t from, const std::string& name) {
    const size_t a = svg.find(" " + name + "=\"", from) + name.size() + 3;
    return std::stod(svg.substr(a, svg.find('"', a) - a));
  };
  for (const MapTree& t : map_.trees) {
    SCOPED_TRACE(t.id);
    const size_t at = svg.find("<circle id=\"tree-" + std::to_string(t.id) + "\"");
    ASSERT_NE(at, std::string::npos);
    const Eigen::Vector2d p = px.to_px(t.position);
    EXPECT_NEAR(attr(at, "cx"), p.x(), 0.006);  // written with 2 decimals
    EXPECT_NEAR(attr(at, "cy"), p.y(), 0.006);
    EXPECT_NEAR(attr(at, "r"), std::max(2.0, 5.0 * t.diameter_m), 0.006);
  }
}

TEST_F(ExportVictoriaPark, PngIsTreeColouredAtTheTreesOnly) {
  const cv::Mat img = cv::imread((dir_ / "out" / "map.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  // The extent holds the occupancy grid `run` wrote beside map.json, drawn under the trees.
  ExportOptions o;
  o.grid = std::make_shared<const GridMap>(load_grid_files((dir_ / "run" / "grid.yaml").string()));
  const PixelMapping px{drawn_extent(map_, {}, o), 20.0};  // the default PNG resolution
  EXPECT_EQ(img.cols, static_cast<int>(std::ceil(px.width_px())));
  EXPECT_EQ(img.rows, static_cast<int>(std::ceil(px.height_px())));
  // Tree centres are tree-coloured (a neighbouring disc's outline or the axes may cover a few).
  size_t coloured = 0;
  for (const MapTree& t : map_.trees) {
    const Eigen::Vector2d p = px.to_px(t.position);
    coloured +=
        test::is_tree_colour(img.at<cv::Vec3b>(static_cast<int>(p.y()), static_cast<int>(p.x())));
  }
  EXPECT_GE(coloured, map_.trees.size() * 9 / 10) << coloured << " of " << map_.trees.size();
  // The tree colours appear nowhere else: every such pixel lies on some disc (radius + 2 px
  // for the antialiased outline).
  size_t tree_pixels = 0, strays = 0;
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      if (!test::is_tree_colour(img.at<cv::Vec3b>(v, u))) continue;
      ++tree_pixels;
      const Eigen::Vector2d q(u + 0.5, v + 0.5);
      bool on_a_disc = false;
      for (const MapTree& t : map_.trees) {
        const double r = std::max(2.0, 10.0 * t.diameter_m) + 2.0;
        if ((px.to_px(t.position) - q).squaredNorm() <= r * r) on_a_disc = true;
      }
      strays += !on_a_disc;
    }
  }
  EXPECT_GT(tree_pixels, map_.trees.size() * 9);  // at least ~ a 2 px disc each
  EXPECT_EQ(strays, 0u);
}

TEST_F(ExportVictoriaPark, GeoJsonHasAPointPerTreeInWgs84) {
  const auto geo = nlohmann::json::parse(file_bytes(dir_ / "out" / "map.geojson"));
  ASSERT_EQ(geo["features"].size(), map_.trees.size() + 1);  // the trees and the trajectory
  EXPECT_EQ(geo["parkmap_frame"]["origin_lat_deg"], kOrigin.lat_deg);
  for (size_t k = 0; k < map_.trees.size(); ++k) {
    const MapTree& t = map_.trees[k];
    SCOPED_TRACE(t.id);
    const auto& feature = geo["features"][k];
    EXPECT_EQ(feature["properties"]["kind"], "tree");
    EXPECT_EQ(feature["id"], t.id);
    EXPECT_EQ(feature["geometry"]["type"], "Point");
    const LatLon ll = local_to_wgs84(kOrigin, t.position);
    EXPECT_NEAR(feature["geometry"]["coordinates"][0].get<double>(), ll.lon_deg, 1e-9);
    EXPECT_NEAR(feature["geometry"]["coordinates"][1].get<double>(), ll.lat_deg, 1e-9);
    EXPECT_EQ(feature["properties"]["diameter_m"], t.diameter_m);
    EXPECT_EQ(feature["properties"]["observations"], t.observations);
  }
  EXPECT_EQ(geo["features"].back()["properties"]["kind"], "trajectory");
  EXPECT_EQ(geo["features"].back()["properties"]["poses"], map_.trajectory.size());
}

}  // namespace
}  // namespace parkmap::cli
