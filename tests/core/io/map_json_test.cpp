#include "core/io/map_json.h"

#include <gtest/gtest.h>

#include "core/io/diagnostic.h"
#include "core/io/params_json.h"
#include "tests/core/io/map_export_helpers.h"

namespace parkmap {
namespace {

using test::ScratchDir;

void expect_same_vehicles(const VehicleMap& a, const VehicleMap& b) {
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (size_t i = 0; i < a.vehicles.size(); ++i) {
    const MapVehicle &u = a.vehicles[i], &v = b.vehicles[i];
    SCOPED_TRACE("vehicle " + std::to_string(u.id));
    EXPECT_EQ(u.id, v.id);
    // Doubles are written in their shortest round-trip form: read back bit for bit.
    EXPECT_EQ(u.pose.x, v.pose.x);
    EXPECT_EQ(u.pose.y, v.pose.y);
    EXPECT_EQ(u.pose.theta, v.pose.theta);
    EXPECT_EQ(u.length_m, v.length_m);
    EXPECT_EQ(u.width_m, v.width_m);
    EXPECT_EQ(u.cov, v.cov);
    EXPECT_EQ(u.support, v.support);
    EXPECT_EQ(u.observations, v.observations);
    EXPECT_EQ(u.first_seen_s, v.first_seen_s);
    EXPECT_EQ(u.last_seen_s, v.last_seen_s);
  }
}

TEST(MapJson, FileRoundTripKeepsEveryField) {
  VehicleMap map = test::sample_map();
  map.vehicles[0].pose.x = 0.1 + 0.2;  // not representable in few digits
  map.vehicles[1].cov(2, 0) = 1e-300;
  map.params.vehicle.length_m = 4.2;
  map.params.slam.particles = 37;
  ScratchDir dir;
  save_map_file(dir.file("map.json"), map);
  const VehicleMap back = load_map_file(dir.file("map.json"));
  expect_same_vehicles(map, back);
  EXPECT_EQ(params_to_json(back.params), params_to_json(map.params));
  EXPECT_EQ(back.params.vehicle.length_m, 4.2);
  EXPECT_EQ(back.source_log, map.source_log);
  EXPECT_EQ(back.source_scans, 25);
  // Written again, the document is identical.
  EXPECT_EQ(map_to_json(back), map_to_json(map));
}

TEST(MapJson, DocumentFollowsTheDesignSchema) {
  const nlohmann::json j = map_to_json(test::sample_map());
  EXPECT_EQ(j["format"], "parkmap.map/1");
  EXPECT_EQ(j["vehicle_model"]["length_m"], 4.5);
  ASSERT_EQ(j["vehicles"].size(), 3u);
  const auto& v = j["vehicles"][1];
  EXPECT_EQ(v["id"], 8);
  EXPECT_EQ(v["x_m"], -5.0);
  EXPECT_EQ(v["cov"].size(), 9u);
  EXPECT_EQ(v["cov"][4], 0.09);    // row-major: (y, y)
  EXPECT_EQ(v["cov"][5], -0.002);  // (y, theta)
  EXPECT_EQ(j["source"]["scans"], 25);
  EXPECT_TRUE(j["params"].contains("slam"));
}

TEST(MapJson, MissingOptionalFieldsTakeTheVehicleModel) {
  const auto j = nlohmann::json::parse(R"({"format": "parkmap.map/1",
      "params": {"vehicle": {"length_m": 5.0, "width_m": 2.0}},
      "vehicles": [{"id": 1, "x_m": 1.5, "y_m": -2, "theta_rad": 0.25}]})");
  const VehicleMap map = map_from_json(j);
  ASSERT_EQ(map.vehicles.size(), 1u);
  EXPECT_EQ(map.vehicles[0].length_m, 5.0);
  EXPECT_EQ(map.vehicles[0].width_m, 2.0);
  EXPECT_EQ(map.vehicles[0].pose.y, -2.0);
  EXPECT_EQ(map.vehicles[0].cov, Eigen::Matrix3d::Zero());
}

std::string error_of(const std::string& text) {
  try {
    map_from_json(nlohmann::json::parse(text), "m.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MapJson, MalformedDocumentsAreInputErrorsNamingTheField) {
  EXPECT_NE(error_of("[]").find("m.json: expected a JSON object"), std::string::npos);
  EXPECT_NE(error_of(R"({"format": "parkmap.truth/1", "vehicles": []})")
                .find("expected \"format\": \"parkmap.map/1\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "parkmap.map/1"})").find("\"vehicles\" array"),
            std::string::npos);
  const std::string cov = error_of(R"({"format": "parkmap.map/1", "vehicles": [
      {"id": 1, "x_m": 0, "y_m": 0, "theta_rad": 0},
      {"id": 2, "x_m": 0, "y_m": 0, "theta_rad": 0, "cov": [1, 2]}]})");
  EXPECT_NE(cov.find("vehicles[1].cov: expected 9 numbers"), std::string::npos) << cov;
  const std::string missing =
      error_of(R"({"format": "parkmap.map/1", "vehicles": [{"id": 1, "x_m": 0}]})");
  EXPECT_NE(missing.find("m.json: vehicles[0]"), std::string::npos) << missing;
  const std::string params = error_of(
      R"({"format": "parkmap.map/1", "vehicles": [], "params": {"slam": {"particles": -4}}})");
  EXPECT_NE(params.find("params.slam.particles"), std::string::npos) << params;
}

TEST(MapJson, LoadReportsFileProblems) {
  ScratchDir dir;
  EXPECT_THROW(load_map_file(dir.file("absent.json")), IoError);
  // 0-based offsets of the offending byte: the 'x' at 11, and the end of a truncated text.
  const std::string bad_token = "{\"format\": x}";
  const std::string truncated = "{\"format\": \"parkmap.map/1\", \"vehicles\": [";
  for (const auto& [text, offset] : {std::pair{bad_token, 11}, std::pair{truncated, 41}}) {
    test::write_text_file(dir.file("broken.json"), text);
    try {
      load_map_file(dir.file("broken.json"));
      ADD_FAILURE() << "expected InputError for " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.diagnostic.file, dir.file("broken.json"));
      EXPECT_EQ(e.diagnostic.byte_offset, offset) << text;
      EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos);
    }
  }
}

TEST(MapJson, SaveIsAtomic) {
  const VehicleMap map = test::sample_map();
  test::expect_atomic_write_failures([&](const std::string& path) { save_map_file(path, map); },
                                     "map.json");
}

}  // namespace
}  // namespace parkmap
