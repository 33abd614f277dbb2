#include "core/mapping/tree_map.h"

#include <gtest/gtest.h>

#include "core/io/diagnostic.h"
#include "core/io/map_json.h"

namespace parkmap {
namespace {

TEST(TreeMapTest, MergedPointLandmarksBecomeTrees) {
  MergedLandmark m;
  m.id = 12;
  m.dim = 2;
  m.mean = {3.5, -2.25, 0.0};
  m.cov << 0.04, 0.01, 0.0, 0.01, 0.09, 0.0, 0.0, 0.0, 0.0;
  m.support = 0.42;  // trees carry the largest diameter seen in `support`
  m.observations = 7;
  m.first_seen_s = 1.5;
  m.last_seen_s = 9.0;
  const auto trees = to_map_trees({m});
  ASSERT_EQ(trees.size(), 1u);
  EXPECT_EQ(trees[0].id, 12);
  EXPECT_EQ(trees[0].position, Eigen::Vector2d(3.5, -2.25));
  EXPECT_DOUBLE_EQ(trees[0].diameter_m, 0.42);
  EXPECT_DOUBLE_EQ(trees[0].cov(0, 1), 0.01);
  EXPECT_DOUBLE_EQ(trees[0].cov(1, 1), 0.09);
  EXPECT_EQ(trees[0].observations, 7);
  EXPECT_DOUBLE_EQ(trees[0].last_seen_s, 9.0);
}

TEST(TreeMapTest, MapJsonKeepsTreesAndLeavesVehicleMapsUnchanged) {
  VehicleMap map;
  EXPECT_FALSE(map_to_json(map).contains("trees"));
  MapTree t;
  t.id = 4;
  t.position = {10.25, 7.5};
  t.diameter_m = 0.6;
  t.cov << 0.02, -0.005, -0.005, 0.03;
  t.observations = 33;
  t.first_seen_s = 2.0;
  t.last_seen_s = 80.5;
  map.trees = {t};
  const nlohmann::json j = map_to_json(map);
  ASSERT_TRUE(j.contains("trees"));
  EXPECT_EQ(j["trees"][0]["x_m"], 10.25);
  EXPECT_EQ(j["trees"][0]["cov"].size(), 4u);
  const VehicleMap back = map_from_json(j);
  ASSERT_EQ(back.trees.size(), 1u);
  EXPECT_EQ(back.trees[0].id, 4);
  EXPECT_EQ(back.trees[0].position, t.position);
  EXPECT_DOUBLE_EQ(back.trees[0].diameter_m, 0.6);
  EXPECT_EQ(back.trees[0].cov, t.cov);
  EXPECT_EQ(back.trees[0].observations, 33);
  EXPECT_DOUBLE_EQ(back.trees[0].first_seen_s, 2.0);
  EXPECT_DOUBLE_EQ(back.trees[0].last_seen_s, 80.5);
  EXPECT_TRUE(back.vehicles.empty());

  nlohmann::json bad = j;
  bad["trees"][0].erase("y_m");
  EXPECT_THROW(map_from_json(bad), InputError);
  bad = j;
  bad["trees"][0]["cov"] = {1, 2, 3};
  EXPECT_THROW(map_from_json(bad), InputError);
}

}  // namespace
}  // namespace parkmap
