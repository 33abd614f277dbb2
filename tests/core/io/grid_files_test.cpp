// grid.png + grid.yaml (core/io/grid_files.h): the map_server YAML written exactly, a round trip
// keeps every cell and the geometry, other tools' grey levels are classified by the thresholds,
// and a missing or malformed file is named (with the YAML's line).
#include "core/io/grid_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

class GridFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("parkmap-grid-files-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string yaml() const { return (dir_ / "grid.yaml").string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
  }
  std::string read(const std::string& name) const {
    std::ifstream in(dir_ / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // The error message of loading grid.yaml, "" when it loads.
  std::string load_error() const {
    try {
      load_grid_files(yaml());
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

GridMap sample() {
  GridMap g;
  g.resolution_m = 0.05;
  g.origin_m = {-12.35, 3.4};
  g.image = cv::Mat(3, 4, CV_8UC1, cv::Scalar(GridMap::kUnknown));
  g.image.at<uint8_t>(0, 0) = GridMap::kOccupied;  // top left: largest y, smallest x
  g.image.at<uint8_t>(2, 3) = GridMap::kFree;
  g.image.at<uint8_t>(1, 2) = GridMap::kFree;
  return g;
}

TEST_F(GridFiles, WritesTheMapServerYamlAndATrinaryGreyPng) {
  const auto paths = save_grid_files(yaml(), sample());
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0], (dir_ / "grid.png").string());
  EXPECT_EQ(read("grid.yaml"),
            "image: grid.png\nresolution: 0.05\norigin: [-12.35, 3.4, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n");
  const cv::Mat png = cv::imread((dir_ / "grid.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(png.type(), CV_8UC1);
  EXPECT_EQ(png.cols, 4);
  EXPECT_EQ(png.rows, 3);
  EXPECT_EQ(png.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(png.at<uint8_t>(2, 3), 254);
  EXPECT_EQ(png.at<uint8_t>(0, 1), 205);
}

TEST_F(GridFiles, ARoundTripKeepsEveryCellAndTheGeometry) {
  const GridMap a = sample();
  save_grid_files(yaml(), a);
  const GridMap b = load_grid_files(yaml());
  EXPECT_DOUBLE_EQ(b.resolution_m, 0.05);
  EXPECT_DOUBLE_EQ(b.origin_m.x(), -12.35);
  EXPECT_DOUBLE_EQ(b.origin_m.y(), 3.4);
  ASSERT_EQ(b.image.size(), a.image.size());
  EXPECT_EQ(cv::countNonZero(a.image != b.image), 0);
  // The top-left pixel is the cell at the largest y.
  EXPECT_EQ(b.at({-12.34, 3.4 + 0.149}), GridMap::kOccupied);
  EXPECT_EQ(b.at({-12.34, 3.4 + 0.001}), GridMap::kUnknown);
  EXPECT_EQ(b.at({-12.35 + 0.199, 3.401}), GridMap::kFree);
}

TEST_F(GridFiles, OtherToolsGreyLevelsAreClassifiedByTheThresholds) {
  cv::Mat img(1, 5, CV_8UC1);
  img.at<uint8_t>(0, 0) = 50;   // p = 0.80: occupied
  img.at<uint8_t>(0, 1) = 100;  // p = 0.61: unknown
  img.at<uint8_t>(0, 2) = 240;  // p = 0.06: free
  img.at<uint8_t>(0, 3) = 255;
  img.at<uint8_t>(0, 4) = 0;
  cv::imwrite((dir_ / "other.pgm").string(), img);
  write("grid.yaml",
        "# from elsewhere\nimage: \"other.pgm\"\nresolution: 0.1\norigin: [1, 2, 0]\n"
        "occupied_thresh: 0.7\nfree_thresh: 0.1\nextra: ignored\n");
  const GridMap g = load_grid_files(yaml());
  EXPECT_EQ(g.image.at<uint8_t>(0, 0), GridMap::kOccupied);
  EXPECT_EQ(g.image.at<uint8_t>(0, 1), GridMap::kUnknown);
  EXPECT_EQ(g.image.at<uint8_t>(0, 2), GridMap::kFree);
  EXPECT_EQ(g.image.at<uint8_t>(0, 3), GridMap::kFree);
  EXPECT_EQ(g.image.at<uint8_t>(0, 4), GridMap::kOccupied);
  write("grid.yaml", "image: other.pgm\nresolution: 0.1\norigin: [1, 2, 0]\nnegate: 1\n");
  EXPECT_EQ(load_grid_files(yaml()).image.at<uint8_t>(0, 3), GridMap::kOccupied);
}

TEST_F(GridFiles, MissingOrMalformedFilesAreNamedWithTheLine) {
  EXPECT_NE(load_error().find("cannot open grid file " + yaml()), std::string::npos);
  save_grid_files(yaml(), sample());
  EXPECT_EQ(load_error(), "");
  write("grid.yaml", "image: grid.png\nresolution: fine\norigin: [0, 0, 0]\n");
  EXPECT_EQ(load_error(), yaml() + ":2: resolution: expected a number, got 'fine'");
  write("grid.yaml", "image: grid.png\nresolution: 0.05\n\norigin: [0, 0]\n");
  EXPECT_EQ(load_error(), yaml() + ":4: origin: expected 3 numbers [x, y, yaw], got 2");
  write("grid.yaml", "image: grid.png\nresolution: 0.05\norigin 0\n");
  EXPECT_EQ(load_error(), yaml() + ":3: expected 'key: value', got 'origin 0'");
  write("grid.yaml", "image: grid.png\nresolution: 0.05\norigin: [0, 0, 0.5]\n");
  EXPECT_NE(load_error().find(":3: origin: a rotated grid"), std::string::npos);
  write("grid.yaml", "image: grid.png\nresolution: 0.05\norigin: [0, 0, 0]\nmode: raw\n");
  EXPECT_NE(load_error().find(":4: mode: raw is not supported"), std::string::npos);
  write("grid.yaml", "image: grid.png\norigin: [0, 0, 0]\n");
  EXPECT_EQ(load_error(), yaml() + ": no 'resolution:' key");
  write("grid.yaml", "image: none.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  EXPECT_NE(load_error().find("cannot open grid image " + (dir_ / "none.png").string()),
            std::string::npos);
  write("none.png", "not a png");
  EXPECT_EQ(load_error(), (dir_ / "none.png").string() + ": not an image OpenCV can read");
  EXPECT_THROW(load_grid_files(yaml()), InputError);
}

}  // namespace
}  // namespace parkmap
