#include "core/sim/truth.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

#include "core/io/diagnostic.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

std::string temp_path(const std::string& name) {
  return test::binary_dir() + "/truth_test_" + name;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(Truth, SaveThenLoadKeepsVehiclesAndTrajectory) {
  Truth t;
  t.vehicles.push_back({Pose2(12.3456, -4.0201, 1.5541), 4.61, 1.83});
  t.vehicles.push_back({Pose2(-3.0, 7.25, -0.3), 3.9, 1.65});
  t.trajectory.push_back({0.0, Pose2(0.0, 0.0, 0.0)});
  t.trajectory.push_back({0.0133333, Pose2(0.02667, 0.00012, 0.0031)});
  const std::string path = temp_path("roundtrip.json");
  save_truth_file(path, t);
  const Truth back = load_truth_file(path);
  ASSERT_EQ(back.vehicles.size(), 2u);
  ASSERT_EQ(back.trajectory.size(), 2u);
  EXPECT_NEAR(back.vehicles[0].pose.x, 12.3456, 1e-4);
  EXPECT_NEAR(back.vehicles[0].pose.y, -4.0201, 1e-4);
  EXPECT_NEAR(back.vehicles[0].pose.theta, 1.5541, 1e-6);
  EXPECT_NEAR(back.vehicles[1].length_m, 3.9, 1e-4);
  EXPECT_NEAR(back.vehicles[1].width_m, 1.65, 1e-4);
  EXPECT_NEAR(back.trajectory[1].t_s, 0.0133333, 1e-6);
  EXPECT_NEAR(back.trajectory[1].pose.x, 0.02667, 1e-5);
  EXPECT_NEAR(back.trajectory[1].pose.theta, 0.0031, 1e-7);
  std::remove(path.c_str());
}

TEST(Truth, AxisIsStoredModuloPi) {
  Truth t;
  t.vehicles.push_back({Pose2(0.0, 0.0, 2.0), 4.5, 1.8});  // axis 2 rad == 2 - pi
  const std::string path = temp_path("axis.json");
  save_truth_file(path, t);
  EXPECT_NEAR(load_truth_file(path).vehicles[0].pose.theta, 2.0 - kPi, 1e-6);
  std::remove(path.c_str());
}

TEST(Truth, EveryVehicleIsWrittenWithItsClass) {
  Truth t;
  t.vehicles.push_back({Pose2(0.0, 0.0, 0.0), 5.0, 2.0});  // a van by its population
  t.vehicles.push_back({Pose2(5.0, 0.0, 0.0), 4.2, 1.8});
  t.vehicles.push_back({Pose2(10.0, 0.0, 0.0), 5.6, 2.1});  // no entry: a van by its length
  t.classes = {VehicleClass::kVan, VehicleClass::kCar};
  const std::string path = temp_path("classes.json");
  save_truth_file(path, t);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"width_m\": 2.0000, \"class\": \"van\"}"), std::string::npos) << text;
  EXPECT_NE(text.find("\"width_m\": 1.8000, \"class\": \"car\"}"), std::string::npos) << text;
  const Truth back = load_truth_file(path);
  const std::vector<VehicleClass> expected = {VehicleClass::kVan, VehicleClass::kCar,
                                              VehicleClass::kVan};
  EXPECT_EQ(back.classes, expected);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(truth_class(back, i), expected[i]) << i;
  std::remove(path.c_str());
}

TEST(Truth, AFileWithoutClassesIsReadAndClassifiedByLength) {
  const std::string path = temp_path("no_class.json");
  write_text(path, R"({"format": "parkmap.truth/1", "vehicles": [
      {"x_m": 1, "y_m": 2, "theta_rad": 0, "length_m": 4.5, "width_m": 1.8},
      {"x_m": 9, "y_m": 2, "theta_rad": 0, "length_m": 5.3, "width_m": 2.1},
      {"x_m": 15, "y_m": 2, "theta_rad": 0, "length_m": 5.29, "width_m": 2.0, "class": "van"}],
      "trajectory": []})");
  const Truth t = load_truth_file(path);
  ASSERT_EQ(t.classes.size(), 3u);
  EXPECT_EQ(t.classes[0], VehicleClass::kCar);
  EXPECT_EQ(t.classes[1], VehicleClass::kVan);  // 5.3 m is a van's length
  EXPECT_EQ(t.classes[2], VehicleClass::kVan);  // as the file says
  write_text(path, R"({"format": "parkmap.truth/1", "vehicles": [
      {"x_m": 1, "y_m": 2, "theta_rad": 0, "length_m": 4.5, "width_m": 1.8, "class": "lorry"}],
      "trajectory": []})");
  try {
    load_truth_file(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": vehicles[0].class: expected \"car\" or \"van\", "
                                                "got \"lorry\""),
              std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
}

TEST(Truth, ErrorsNameTheFileAndTheKey) {
  const std::string path = temp_path("bad.json");
  write_text(path, R"({"format": "parkmap.truth/1", "vehicles": [{"x_m": 1, "y_m": 2,
      "theta_rad": 0, "length_m": "long", "width_m": 1.8}], "trajectory": []})");
  try {
    load_truth_file(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": vehicles[0].length_m: expected a number"),
              std::string::npos)
        << e.what();
  }
  write_text(path, R"({"format": "parkmap.map/1", "vehicles": [], "trajectory": []})");
  EXPECT_THROW(load_truth_file(path), InputError);
  write_text(path, R"({"format": "parkmap.truth/1", "vehicles": [})");
  try {
    load_truth_file(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_GE(e.diagnostic.byte_offset, 0);
    EXPECT_EQ(e.diagnostic.file, path);
  }
  write_text(path, R"({"format": "parkmap.truth/1", "vehicles": [],
      "trajectory": [{"t_s": 0, "x_m": 0, "theta_rad": 0}]})");
  try {
    load_truth_file(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory[0]: missing key \"y_m\""), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(load_truth_file(temp_path("does-not-exist.json")), IoError);
}

}  // namespace
}  // namespace parkmap
