#include "core/io/saved_structure_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/io/diagnostic.h"
#include "core/io/grid_files.h"
#include "core/io/structure_csv.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

namespace fs = std::filesystem;

// structure.csv first, else the grid's occupied cells, else nothing; a bad file is named.
TEST(SavedStructureFiles, ReadsTheStructureOrTheGridBesideTheMap) {
  const fs::path dir = test::binary_dir() + "/saved_structure-" + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string map = (dir / "map.json").string();
  EXPECT_FALSE(load_saved_structure(map).has_value());

  GridMap grid;
  grid.image = cv::Mat(4, 6, CV_8UC1, cv::Scalar(GridMap::kFree));
  grid.image.at<uint8_t>(1, 2) = GridMap::kOccupied;
  grid.resolution_m = 0.5;
  save_grid_files((dir / "grid.yaml").string(), grid);
  const auto from_grid = load_saved_structure(map);
  ASSERT_TRUE(from_grid.has_value());
  EXPECT_EQ(from_grid->from, (dir / "grid.yaml").string());
  EXPECT_EQ(from_grid->points.size(), 1u);

  save_structure_csv((dir / "structure.csv").string(), {{1.0, 2.0}, {3.0, -4.0}});
  const auto from_csv = load_saved_structure(map);
  ASSERT_TRUE(from_csv.has_value());
  EXPECT_EQ(from_csv->from, (dir / "structure.csv").string());
  ASSERT_EQ(from_csv->points.size(), 2u);
  EXPECT_DOUBLE_EQ(from_csv->points[1].y(), -4.0);

  {
    std::ofstream bad(dir / "structure.csv");
    bad << "not,a header\n";
  }
  try {
    load_saved_structure(map);
    ADD_FAILURE() << "a structure.csv without its header was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("structure.csv"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace parkmap
