#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/io/diagnostic.h"
#include "core/sim/layout.h"
#include "core/sim/presets.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

using nlohmann::json;

json minimal() {
  return json::parse(R"({"format": "parkmap.layout/1", "name": "t",
    "rows": [{"start": [0, 0], "bays": 4}],
    "path": {"waypoints": [{"at": [0, -5]}, {"at": [20, -5], "speed_mps": 3}]}})");
}

std::string error_of(const json& j) {
  try {
    layout_from_json(j, "lot.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LayoutJson, MinimalLayoutGetsTheDocumentedDefaults) {
  const Layout l = layout_from_json(minimal(), "lot.json");
  ASSERT_EQ(l.rows.size(), 1u);
  EXPECT_EQ(l.rows[0].bays, 4);
  EXPECT_EQ(l.rows[0].style, BayStyle::kPerpendicular);
  EXPECT_NEAR(l.rows[0].car_angle_rad, kPi / 2, 1e-12);
  EXPECT_EQ(l.rows[0].pitch_m, 2.5);
  EXPECT_EQ(l.rows[0].side, +1);
  ASSERT_EQ(l.path.waypoints.size(), 2u);
  EXPECT_EQ(l.path.waypoints[0].speed_mps, 2.0);
  EXPECT_EQ(l.path.waypoints[1].speed_mps, 3.0);
  EXPECT_FALSE(l.path.loop);
  EXPECT_EQ(l.cars.length_min_m, 3.8);
  EXPECT_EQ(l.cars.width_max_m, 2.0);
}

TEST(LayoutJson, EveryPresetSurvivesARoundTrip) {
  for (const auto& name : preset_names()) {
    const json j = layout_to_json(preset_layout(name));
    const json again = layout_to_json(layout_from_json(j, name));
    EXPECT_EQ(j, again) << name;
  }
}

TEST(LayoutJson, ErrorsNameTheFileAndTheKey) {
  json j = minimal();
  j["rows"][0]["bays"] = -3;
  EXPECT_EQ(error_of(j), "lot.json: rows[0].bays: expected an integer in [1, 1000], got number -3");
  j = minimal();
  j["rows"][0].erase("bays");
  EXPECT_EQ(error_of(j), "lot.json: rows[0].bays: missing (required)");
  j = minimal();
  j["rows"][0]["bayz"] = 3;
  EXPECT_EQ(error_of(j), "lot.json: rows[0].bayz: unknown key");
  j = minimal();
  j["rows"][0]["style"] = "diagonal";
  EXPECT_NE(
      error_of(j).find("rows[0].style: expected \"perpendicular\", \"angled\" or \"parallel\""),
      std::string::npos);
  j = minimal();
  j["rows"][0]["angle_deg"] = 45;
  EXPECT_NE(error_of(j).find("rows[0].angle_deg: only angled rows take an angle"),
            std::string::npos);
  j = minimal();
  j["rows"][0]["start"] = {1, 2, 3};
  EXPECT_NE(error_of(j).find("rows[0].start: expected a point [x, y]"), std::string::npos);
  j = minimal();
  j["path"]["waypoints"][1]["speed_mps"] = 0;
  EXPECT_NE(error_of(j).find("path.waypoints[1].speed_mps: expected a number in [0.1, 30]"),
            std::string::npos);
  j = minimal();
  j.erase("path");
  EXPECT_EQ(error_of(j), "lot.json: path: missing (required)");
  j = minimal();
  j["walls"] = {{{"points", {{0, 0}}}}};
  EXPECT_NE(error_of(j).find("walls[0].points: expected an array of >= 2 points"),
            std::string::npos);
  j = minimal();
  j["cars"] = {{"length_m", {5.0, 4.0}}};
  EXPECT_NE(error_of(j).find("cars.length_m: expected [min, max]"), std::string::npos);
  j = minimal();
  j["format"] = "parkmap.map/1";
  EXPECT_NE(error_of(j).find("lot.json: format: expected \"parkmap.layout/1\""), std::string::npos);
  j = minimal();
  j["vehicles"] = {{{"x_m", 1.0}}};
  EXPECT_EQ(error_of(j), "lot.json: vehicles[0].y_m: missing (required)");
  EXPECT_EQ(error_of(json::array()), "lot.json: expected an object, got array []");
}

TEST(LayoutJson, ARowsOwnCarsOverrideTheLayoutsAndSurviveARoundTrip) {
  json j = minimal();
  j["cars"] = {{"length_m", {3.5, 5.0}}, {"dark_fraction", 0.3}};
  j["rows"].push_back({{"start", {0, 10}}, {"bays", 3}});
  j["rows"][0]["cars"] = {{"length_m", {5.3, 6.5}}, {"width_m", {2.0, 2.3}}};
  const Layout l = layout_from_json(j, "lot.json");
  ASSERT_EQ(l.rows.size(), 2u);
  ASSERT_TRUE(l.rows[0].cars.has_value());
  const CarPopulation& vans = *l.rows[0].cars;
  EXPECT_EQ(vans.length_min_m, 5.3);
  EXPECT_EQ(vans.length_max_m, 6.5);
  EXPECT_EQ(vans.width_min_m, 2.0);
  EXPECT_EQ(vans.width_max_m, 2.3);
  EXPECT_EQ(vans.dark_fraction, 0.3);        // left out: the layout's value
  EXPECT_EQ(vans.corner_radius_m, 0.25);     // left out by both: the default
  EXPECT_FALSE(l.rows[1].cars.has_value());  // no "cars": the layout's population
  EXPECT_EQ(l.cars.length_min_m, 3.5);

  const json out = layout_to_json(l);
  EXPECT_EQ(out["rows"][0]["cars"]["length_m"], json::array({5.3, 6.5}));
  EXPECT_EQ(out["rows"][0]["cars"]["dark_fraction"], 0.3);
  EXPECT_FALSE(out["rows"][1].contains("cars"));
  const Layout back = layout_from_json(out, "again.json");
  ASSERT_TRUE(back.rows[0].cars.has_value());
  EXPECT_EQ(back.rows[0].cars->length_min_m, 5.3);
  EXPECT_EQ(back.rows[0].cars->width_max_m, 2.3);
  EXPECT_FALSE(back.rows[1].cars.has_value());
  EXPECT_EQ(layout_to_json(back), out);
}

TEST(LayoutJson, ErrorsInARowsCarsNameTheKey) {
  json j = minimal();
  j["rows"][0]["cars"] = {{"length_m", {6.0, 5.0}}};
  EXPECT_EQ(error_of(j),
            "lot.json: rows[0].cars.length_m: expected [min, max] within [2, 12], got array "
            "[6.0,5.0]");
  j = minimal();
  j["rows"][0]["cars"] = {{"dark_fraction", 2}};
  EXPECT_NE(error_of(j).find("rows[0].cars.dark_fraction: expected a number in [0, 1]"),
            std::string::npos);
  j = minimal();
  j["rows"][0]["cars"] = {{"length", {4.0, 5.0}}};
  EXPECT_EQ(error_of(j), "lot.json: rows[0].cars.length: unknown key");
  j = minimal();
  j["rows"][0]["cars"] = 5;
  EXPECT_EQ(error_of(j), "lot.json: rows[0].cars: expected an object, got number 5");
}

TEST(LayoutJson, FileErrorsGiveTheByteOffsetOrIoError) {
  const std::string path = test::binary_dir() + "/layout_json_test_bad.json";
  std::ofstream(path) << "{\"rows\": [\n  {\"start\": [0, 0],,}\n]}";
  try {
    load_layout_file(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic.file, path);
    EXPECT_NEAR(static_cast<double>(e.diagnostic.byte_offset), 31.0, 1.0);  // the second comma
  }
  std::remove(path.c_str());
  EXPECT_THROW(load_layout_file(path), IoError);
}

TEST(LayoutJson, SaveAndLoadAFile) {
  const std::string path = test::binary_dir() + "/layout_json_test_street.json";
  save_layout_file(path, preset_layout("street"));
  const Layout l = load_layout_file(path);
  EXPECT_EQ(l.name, "street");
  EXPECT_EQ(layout_to_json(l), layout_to_json(preset_layout("street")));
  std::remove(path.c_str());
}

TEST(LayoutJson, BundledExampleLayoutsLoad) {
  int n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(test::source_dir() + "/resources/layouts")) {
    if (e.path().extension() != ".json") continue;
    const Layout l = load_layout_file(e.path().string());
    EXPECT_FALSE(l.path.waypoints.empty()) << e.path();
    EXPECT_FALSE(l.rows.empty() && l.vehicles.empty()) << e.path();
    ++n;
  }
  EXPECT_GE(n, 2);
}

}  // namespace
}  // namespace parkmap
