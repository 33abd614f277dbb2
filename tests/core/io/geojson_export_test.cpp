#include "core/io/geojson_export.h"

#include <gtest/gtest.h>

#include "tests/core/io/map_export_helpers.h"

namespace parkmap {
namespace {

using nlohmann::json;

// Twice the signed area of a closed ring (positive = counter-clockwise).
double twice_signed_area(const json& ring) {
  double a = 0.0;
  for (size_t i = 0; i + 1 < ring.size(); ++i) {
    a += ring[i][0].get<double>() * ring[i + 1][1].get<double>() -
         ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  }
  return a;
}

// RFC 7946 structure checks shared by both frames.
void expect_valid_feature_collection(const json& fc, size_t features) {
  EXPECT_EQ(fc["type"], "FeatureCollection");
  ASSERT_EQ(fc["features"].size(), features);
  for (const auto& f : fc["features"]) {
    EXPECT_EQ(f["type"], "Feature");
    ASSERT_TRUE(f["properties"].is_object());
    const auto& g = f["geometry"];
    if (g["type"] == "Polygon") {
      ASSERT_EQ(g["coordinates"].size(), 1u);  // exterior ring only
      const auto& ring = g["coordinates"][0];
      ASSERT_EQ(ring.size(), 5u);
      EXPECT_EQ(ring.front(), ring.back());     // closed (3.1.6)
      EXPECT_GT(twice_signed_area(ring), 0.0);  // counter-clockwise (right-hand rule)
    } else if (g["type"] == "Point") {
      ASSERT_EQ(g["coordinates"].size(), 2u);  // one position
    } else {
      EXPECT_EQ(g["type"], "LineString");
      EXPECT_GE(g["coordinates"].size(), 2u);
    }
    const json positions = g["type"] == "Polygon" ? g["coordinates"][0]
                           : g["type"] == "Point" ? json::array({g["coordinates"]})
                                                  : g["coordinates"];
    for (const auto& ring : positions) {
      ASSERT_EQ(ring.size(), 2u);
      const double x = ring[0], y = ring[1];
      EXPECT_GE(x, fc["bbox"][0].get<double>());
      EXPECT_GE(y, fc["bbox"][1].get<double>());
      EXPECT_LE(x, fc["bbox"][2].get<double>());
      EXPECT_LE(y, fc["bbox"][3].get<double>());
    }
  }
}

TEST(GeoJsonExport, LocalFrameKeepsMetres) {
  const VehicleMap map = test::sample_map();
  const json fc = json::parse(map_to_geojson(map).dump());
  expect_valid_feature_collection(fc, 4);
  EXPECT_NE(fc["parkmap_frame"]["crs"].get<std::string>().find("local"), std::string::npos);
  const auto& v = fc["features"][0];
  EXPECT_EQ(v["id"], 3);
  EXPECT_EQ(v["properties"]["kind"], "vehicle");
  EXPECT_EQ(v["properties"]["x_m"], 10.0);
  EXPECT_NEAR(v["properties"]["sigma_y_m"].get<double>(), 0.3, 1e-12);  // sqrt(0.09)
  // Vehicle 3 at (10, 5), theta 0, 4.5 x 1.8: corners from (+L/2, -W/2), counter-clockwise.
  EXPECT_EQ(v["geometry"]["coordinates"][0],
            json::parse("[[12.25, 4.1], [12.25, 5.9], [7.75, 5.9], [7.75, 4.1], [12.25, 4.1]]"));
  const auto& t = fc["features"][3];
  EXPECT_EQ(t["properties"]["kind"], "trajectory");
  EXPECT_EQ(t["properties"]["poses"], 24);
  EXPECT_EQ(t["properties"]["t_end_s"], 11.5);
  EXPECT_EQ(t["geometry"]["coordinates"].back(), json::parse("[15, 8]"));
  EXPECT_EQ(fc["bbox"], json::parse("[-5.9, -10.25, 15, 8]"));
}

TEST(GeoJsonExport, Wgs84UsesLonLatOrderAndTheGivenOrigin) {
  const VehicleMap map = test::sample_map();
  // Somewhere in Grenoble (the paper's lab), local +x pointing north-east.
  const GeoOrigin origin{45.1885, 5.7245, 45.0};
  const json fc = json::parse(map_to_geojson(map, origin).dump());
  expect_valid_feature_collection(fc, 4);
  EXPECT_EQ(fc["parkmap_frame"]["origin_lat_deg"], 45.1885);
  for (size_t k = 0; k < map.vehicles.size(); ++k) {
    const MapVehicle& v = map.vehicles[k];
    const auto& ring = fc["features"][k]["geometry"]["coordinates"][0];
    const auto corners = v.box().corners();
    for (int c = 0; c < 4; ++c) {
      const LatLon ll = local_to_wgs84(origin, corners[static_cast<size_t>(c)]);
      EXPECT_NEAR(ring[c][0].get<double>(), ll.lon_deg, 1e-9);  // longitude first
      EXPECT_NEAR(ring[c][1].get<double>(), ll.lat_deg, 1e-9);
      EXPECT_NEAR(ring[c][0].get<double>(), 5.7245, 3e-4);  // within ~25 m of the origin
      EXPECT_NEAR(ring[c][1].get<double>(), 45.1885, 3e-4);
    }
  }
  // Local +x at heading 45: the 15 m leg of the trajectory ends north-east of the origin.
  const auto& line = fc["features"][3]["geometry"]["coordinates"];
  EXPECT_GT(line[15][0].get<double>(), line[0][0].get<double>());
  EXPECT_GT(line[15][1].get<double>(), line[0][1].get<double>());
  // A vehicle at theta 0 lies along local x: compass bearing 45; theta pi/2 -> 135 (mod 180).
  EXPECT_NEAR(fc["features"][0]["properties"]["axis_bearing_deg"].get<double>(), 45.0, 1e-6);
  EXPECT_NEAR(fc["features"][1]["properties"]["axis_bearing_deg"].get<double>(), 135.0, 1e-6);
  EXPECT_NEAR(fc["features"][2]["properties"]["axis_bearing_deg"].get<double>(), 0.0, 1e-6);
}

TEST(GeoJsonExport, RingsStayCounterClockwiseForEveryHeading) {
  const VehicleMap map = test::sample_map();
  for (double heading : {0.0, 90.0, 180.0, 270.0, -33.0}) {
    SCOPED_TRACE(heading);
    expect_valid_feature_collection(
        json::parse(map_to_geojson(map, GeoOrigin{-33.9, 18.4, heading}).dump()), 4);
  }
}

TEST(GeoJsonExport, ShortTrajectoryIsLeftOut) {
  VehicleMap map = test::sample_map();
  map.trajectory.resize(1);  // a LineString needs two positions
  EXPECT_EQ(map_to_geojson(map)["features"].size(), 3u);
  EXPECT_FALSE(map_to_geojson(VehicleMap{}).contains("bbox"));
}

TEST(GeoJsonExport, TreesArePointsWithTheirProperties) {
  const VehicleMap map = test::sample_tree_map();
  const json fc = json::parse(map_to_geojson(map).dump());
  expect_valid_feature_collection(fc, 4);  // three trees, then the trajectory
  for (size_t k = 0; k < map.trees.size(); ++k) {
    const MapTree& t = map.trees[k];
    SCOPED_TRACE(t.id);
    const auto& f = fc["features"][k];
    EXPECT_EQ(f["id"], t.id);
    EXPECT_EQ(f["geometry"]["type"], "Point");
    EXPECT_EQ(f["geometry"]["coordinates"], json::array({t.position.x(), t.position.y()}));
    const auto& p = f["properties"];
    EXPECT_EQ(p["kind"], "tree");
    EXPECT_EQ(p["id"], t.id);
    EXPECT_EQ(p["x_m"], t.position.x());
    EXPECT_EQ(p["y_m"], t.position.y());
    EXPECT_EQ(p["diameter_m"], t.diameter_m);
    EXPECT_EQ(p["observations"], t.observations);
    EXPECT_EQ(p["first_seen_s"], t.first_seen_s);
    EXPECT_EQ(p["last_seen_s"], t.last_seen_s);
  }
  // sigma: square roots of the covariance diagonal (tree 1: 0.04 and 0.01 m^2; tree 4: 0.09).
  EXPECT_NEAR(fc["features"][0]["properties"]["sigma_x_m"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(fc["features"][0]["properties"]["sigma_y_m"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(fc["features"][1]["properties"]["sigma_x_m"].get<double>(), 0.3, 1e-12);
  EXPECT_EQ(fc["features"][3]["properties"]["kind"], "trajectory");
  // Tree centres and trajectory: x from -6 (tree 4) to 12.5 (tree 7), y from -2 to 7.
  EXPECT_EQ(fc["bbox"], json::parse("[-6, -2, 12.5, 7]"));
}

TEST(GeoJsonExport, TreesInWgs84AreLonLatOfTheirCentres) {
  const VehicleMap map = test::sample_tree_map();
  // Victoria Park, Sydney; local +x pointing west (heading 270).
  const GeoOrigin origin{-33.8863, 151.1950, 270.0};
  const json fc = json::parse(map_to_geojson(map, origin).dump());
  expect_valid_feature_collection(fc, 4);
  for (size_t k = 0; k < map.trees.size(); ++k) {
    const MapTree& t = map.trees[k];
    SCOPED_TRACE(t.id);
    const auto& c = fc["features"][k]["geometry"]["coordinates"];
    const LatLon ll = local_to_wgs84(origin, t.position);
    EXPECT_NEAR(c[0].get<double>(), ll.lon_deg, 1e-9);  // longitude first
    EXPECT_NEAR(c[1].get<double>(), ll.lat_deg, 1e-9);
    // The local metres stay in the properties.
    EXPECT_EQ(fc["features"][k]["properties"]["x_m"], t.position.x());
  }
  // Heading 270: local +x points west, +y (to its left) south, so tree 7 at local (12.5, 7) lies
  // 12.5 m west and 7 m south of the origin (WGS84 at 33.886 deg S: 92.51 km per degree of
  // longitude, 110.92 km per degree of latitude).
  const auto& c7 = fc["features"][2]["geometry"]["coordinates"];
  EXPECT_NEAR((c7[0].get<double>() - 151.1950) * 92.51e3, -12.5, 0.05);
  EXPECT_NEAR((c7[1].get<double>() + 33.8863) * 110.92e3, -7.0, 0.05);
}

TEST(GeoJsonExport, FileRoundTripAndAtomicity) {
  const VehicleMap map = test::sample_map();
  const GeoOrigin origin{1.0, 2.0, 3.0};
  test::ScratchDir dir;
  export_geojson(dir.file("map.geojson"), map, origin);
  EXPECT_EQ(json::parse(test::read_file(dir.file("map.geojson"))),
            json::parse(map_to_geojson(map, origin).dump()));
  test::expect_atomic_write_failures(
      [&](const std::string& path) { export_geojson(path, map, origin); }, "map.geojson");
}

}  // namespace
}  // namespace parkmap
