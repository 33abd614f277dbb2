#include "core/mapping/moved_map.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

TEST(MovedMap, MovesPosesAndTurnsCovariances) {
  VehicleMap map;
  MapVehicle v;
  v.pose = Pose2(2.0, 0.0, 1.2);
  v.cov = Eigen::Vector3d(0.04, 0.01, 0.001).asDiagonal();
  map.vehicles.push_back(v);
  map.trajectory.push_back({0.5, Pose2(1.0, 0.0, 0.0)});
  const double quarter = std::acos(-1.0) / 2.0;
  const VehicleMap out = moved_map(map, Pose2(10.0, 5.0, quarter));
  ASSERT_EQ(out.vehicles.size(), 1u);
  EXPECT_NEAR(out.vehicles[0].pose.x, 10.0, 1e-12);
  EXPECT_NEAR(out.vehicles[0].pose.y, 7.0, 1e-12);
  // 1.2 + pi/2 is past pi/2: the axis wraps by pi.
  EXPECT_NEAR(out.vehicles[0].pose.theta, 1.2 + quarter - 2.0 * quarter, 1e-12);
  // The x variance is now along y.
  EXPECT_NEAR(out.vehicles[0].cov(0, 0), 0.01, 1e-12);
  EXPECT_NEAR(out.vehicles[0].cov(1, 1), 0.04, 1e-12);
  EXPECT_NEAR(out.vehicles[0].cov(2, 2), 0.001, 1e-12);
  EXPECT_NEAR(out.trajectory[0].pose.y, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(out.trajectory[0].t_s, 0.5);
}

// Each vehicle takes the transform nearest the middle of its sightings.
TEST(MovedMap, AlongTransformsMovesEachVehicleByItsTime) {
  VehicleMap map;
  MapVehicle early, late;
  early.pose = Pose2(1.0, 0.0, 0.0);
  early.first_seen_s = 0.0;
  early.last_seen_s = 2.0;  // middle 1.0
  late.pose = Pose2(5.0, 0.0, 0.0);
  late.first_seen_s = 8.0;
  late.last_seen_s = 12.0;  // middle 10.0, after the last transform
  map.vehicles = {early, late};
  const Trajectory transforms = {
      {0.0, Pose2(0.0, 0.0, 0.0)}, {1.2, Pose2(0.5, 0.0, 0.0)}, {6.0, Pose2(0.0, 2.0, 0.0)}};
  const VehicleMap out = moved_map_along(map, transforms);
  EXPECT_NEAR(out.vehicles[0].pose.x, 1.5, 1e-12);  // 1.2 is nearer 1.0 than 0.0
  EXPECT_NEAR(out.vehicles[0].pose.y, 0.0, 1e-12);
  EXPECT_NEAR(out.vehicles[1].pose.x, 5.0, 1e-12);
  EXPECT_NEAR(out.vehicles[1].pose.y, 2.0, 1e-12);
  EXPECT_NEAR(moved_map_along(map, {}).vehicles[1].pose.x, 5.0, 1e-12);
}

}  // namespace
}  // namespace parkmap
