#include "core/io/csv_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "tests/core/io/map_export_helpers.h"

namespace parkmap {
namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, sep)) cells.push_back(cell);
  return cells;
}

TEST(VehiclesCsv, HeaderAndOneRowPerVehicleReadBackExactly) {
  VehicleMap map = test::sample_map();
  map.vehicles[2].pose.x = 1.0 / 3.0;
  test::ScratchDir dir;
  export_vehicles_csv(dir.file("vehicles.csv"), map);
  std::istringstream in(test::read_file(dir.file("vehicles.csv")));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line,
            "id,x_m,y_m,theta_rad,length_m,width_m,support,observations,first_seen_s,last_seen_s,"
            "cov_xx_m2,cov_xy_m2,cov_xtheta_m_rad,cov_yy_m2,cov_ytheta_m_rad,cov_thetatheta_rad2,"
            "length_std_m,width_std_m,class");
  for (const auto& v : map.vehicles) {
    ASSERT_TRUE(std::getline(in, line));
    const auto c = split(line, ',');
    ASSERT_EQ(c.size(), 19u) << line;
    EXPECT_EQ(std::stoi(c[0]), v.id);
    // Shortest round-trip formatting: strtod gives back the very same doubles.
    EXPECT_EQ(std::stod(c[1]), v.pose.x);
    EXPECT_EQ(std::stod(c[2]), v.pose.y);
    EXPECT_EQ(std::stod(c[3]), v.pose.theta);
    EXPECT_EQ(std::stod(c[4]), v.length_m);
    EXPECT_EQ(std::stod(c[5]), v.width_m);
    EXPECT_EQ(std::stod(c[6]), v.support);
    EXPECT_EQ(std::stoi(c[7]), v.observations);
    EXPECT_EQ(std::stod(c[8]), v.first_seen_s);
    EXPECT_EQ(std::stod(c[9]), v.last_seen_s);
    EXPECT_EQ(std::stod(c[10]), v.cov(0, 0));
    EXPECT_EQ(std::stod(c[11]), v.cov(0, 1));
    EXPECT_EQ(std::stod(c[12]), v.cov(0, 2));
    EXPECT_EQ(std::stod(c[13]), v.cov(1, 1));
    EXPECT_EQ(std::stod(c[14]), v.cov(1, 2));
    EXPECT_EQ(std::stod(c[15]), v.cov(2, 2));
    EXPECT_EQ(std::stod(c[16]), v.length_std_m);
    EXPECT_EQ(std::stod(c[17]), v.width_std_m);
    EXPECT_EQ(c[18], to_string(v.size_class));
  }
  EXPECT_FALSE(std::getline(in, line)) << "unexpected extra line: " << line;
}

TEST(VehiclesCsv, KnownRowText) {
  VehicleMap map;
  MapVehicle v;
  v.id = 4;
  v.pose = Pose2(1.25, -2.0, 0.5);
  v.cov(0, 0) = 0.01;
  v.cov(2, 2) = 1e-4;
  v.observations = 3;
  v.length_m = 5.75;
  v.length_std_m = 0.125;
  v.width_std_m = 0.2;
  v.size_class = SizeClass::kVan;
  map.vehicles.push_back(v);
  std::ostringstream out;
  write_vehicles_csv(out, map);
  EXPECT_EQ(out.str().substr(out.str().find('\n') + 1),
            "4,1.25,-2,0.5,5.75,1.8,0,3,0,0,0.01,0,0,0,0,1e-04,0.125,0.2,van\n");
}

TEST(VehiclesCsv, EmptyMapIsJustTheHeader) {
  std::ostringstream out;
  write_vehicles_csv(out, VehicleMap{});
  EXPECT_EQ(out.str(), std::string(kVehiclesCsvHeader) + "\n");
}

TEST(VehiclesCsv, ExportIsAtomic) {
  const VehicleMap map = test::sample_map();
  test::expect_atomic_write_failures(
      [&](const std::string& path) { export_vehicles_csv(path, map); }, "vehicles.csv");
}

TEST(TreesCsv, HeaderAndOneRowPerTreeReadBackExactly) {
  VehicleMap map = test::sample_tree_map();
  map.trees[1].position.x() = -2.0 / 3.0;
  test::ScratchDir dir;
  export_trees_csv(dir.file("trees.csv"), map);
  std::istringstream in(test::read_file(dir.file("trees.csv")));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line,
            "id,x_m,y_m,diameter_m,sigma_x_m,sigma_y_m,observations,first_seen_s,last_seen_s");
  for (const auto& t : map.trees) {
    ASSERT_TRUE(std::getline(in, line));
    const auto c = split(line, ',');
    ASSERT_EQ(c.size(), 9u) << line;
    EXPECT_EQ(std::stoi(c[0]), t.id);
    EXPECT_EQ(std::stod(c[1]), t.position.x());
    EXPECT_EQ(std::stod(c[2]), t.position.y());
    EXPECT_EQ(std::stod(c[3]), t.diameter_m);
    EXPECT_EQ(std::stod(c[4]), std::sqrt(t.cov(0, 0)));
    EXPECT_EQ(std::stod(c[5]), std::sqrt(t.cov(1, 1)));
    EXPECT_EQ(std::stoi(c[6]), t.observations);
    EXPECT_EQ(std::stod(c[7]), t.first_seen_s);
    EXPECT_EQ(std::stod(c[8]), t.last_seen_s);
  }
  EXPECT_FALSE(std::getline(in, line)) << "unexpected extra line: " << line;
  // The first row as text: tree 1 at (2, 3), 0.6 m, sigma 0.2 / 0.1 m, 9 observations.
  std::ostringstream out;
  write_trees_csv(out, test::sample_tree_map());
  EXPECT_EQ(out.str().substr(0, out.str().find('\n', out.str().find('\n') + 1) + 1),
            std::string(kTreesCsvHeader) + "\n1,2,3,0.6,0.2,0.1,9,0.5,2.25\n");
}

TEST(TreesCsv, MapCsvWritesTreesNextToVehiclesOnlyWhenThereAreTrees) {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "trees");
  std::filesystem::create_directories(dir.path() / "vehicles");
  const std::string trees_dir = (dir.path() / "trees").string();
  const std::string vehicles_dir = (dir.path() / "vehicles").string();
  // A tree map: vehicles.csv (just the header: no vehicles) and trees.csv beside it.
  EXPECT_EQ(export_map_csv(trees_dir + "/vehicles.csv", test::sample_tree_map()),
            (std::vector<std::string>{trees_dir + "/vehicles.csv", trees_dir + "/trees.csv"}));
  EXPECT_EQ(test::read_file(trees_dir + "/vehicles.csv"), std::string(kVehiclesCsvHeader) + "\n");
  const std::string trees = test::read_file(trees_dir + "/trees.csv");
  EXPECT_EQ(std::count(trees.begin(), trees.end(), '\n'), 4);  // header and three trees
  // A vehicle map: vehicles.csv alone, as before trees existed.
  EXPECT_EQ(export_map_csv(vehicles_dir + "/vehicles.csv", test::sample_map()),
            std::vector<std::string>{vehicles_dir + "/vehicles.csv"});
  EXPECT_FALSE(std::filesystem::exists(vehicles_dir + "/trees.csv"));
}

TEST(TreesCsv, ExportIsAtomic) {
  const VehicleMap map = test::sample_tree_map();
  test::expect_atomic_write_failures([&](const std::string& path) { export_trees_csv(path, map); },
                                     "trees.csv");
}

}  // namespace
}  // namespace parkmap
