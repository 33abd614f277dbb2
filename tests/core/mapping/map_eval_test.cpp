#include "core/mapping/map_eval.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

MapVehicle mv(int id, double x, double y, double theta) {
  MapVehicle v;
  v.id = id;
  v.pose = Pose2(x, y, 0.0);
  v.pose.theta = theta;
  return v;
}

TEST(MapEval, PrecisionRecallAndErrorsOfAKnownMap) {
  const std::vector<OrientedBox> truth = {{Pose2(0.0, 0.0, 0.0), 4.5, 1.8},
                                          {Pose2(10.0, 0.0, deg2rad(89.0)), 4.5, 1.8},
                                          {Pose2(20.0, 0.0, 0.0), 4.5, 1.8},
                                          {Pose2(30.0, 0.0, 0.0), 4.5, 1.8}};
  const std::vector<MapVehicle> map = {
      mv(1, 0.3, 0.3, 0.0),              // 0.42 m off: matches
      mv(2, 10.0, 0.0, deg2rad(-89.0)),  // 2 deg off modulo 180: matches
      mv(3, 20.0, 0.0, deg2rad(15.0)),   // axis 15 deg off: no match
      mv(4, 50.0, 0.0, 0.0),             // nothing there
      mv(5, 0.1, 0.0, 0.0)};             // nearer to truth 0 than map vehicle 1
  const MapEval e = evaluate_map(map, truth);
  EXPECT_EQ(e.map_vehicles, 5);
  EXPECT_EQ(e.truth_considered, 4);
  // One-to-one nearest first: 5 takes truth 0 (0.1 m), 1 is left without a partner.
  EXPECT_EQ(e.matched, 2);
  EXPECT_DOUBLE_EQ(e.precision(), 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(e.recall(), 2.0 / 4.0);
  EXPECT_NEAR(e.centre_rmse_m, std::sqrt((0.01 + 0.0) / 2.0), 1e-12);  // pairs: 5-0 and 2-1
  EXPECT_NEAR(e.axis_rmse_rad, std::sqrt((0.0 + std::pow(deg2rad(2.0), 2)) / 2.0), 1e-12);
  // Recall over the vehicles considered (e.g. seen in two scans) only.
  const MapEval seen = evaluate_map(map, truth, {true, true, false, false});
  EXPECT_EQ(seen.truth_considered, 2);
  EXPECT_DOUBLE_EQ(seen.recall(), 1.0);
  EXPECT_DOUBLE_EQ(seen.precision(), 2.0 / 5.0);
}

TEST(MapEval, TrajectoryErrorInterpolatesTheTruthInTime) {
  const Trajectory truth = {
      {0.0, Pose2(0.0, 0.0, 0.0)}, {1.0, Pose2(1.0, 0.0, 0.0)}, {2.0, Pose2(2.0, 0.0, 0.0)}};
  // At t = 0.5 the truth is (0.5, 0); the estimate is 0.3 to the side. At 2.0, 0.4 ahead.
  const Trajectory est = {{0.5, Pose2(0.5, 0.3, 0.0)},
                          {2.0, Pose2(2.4, 0.0, 0.0)},
                          {5.0, Pose2(9.0, 9.0, 0.0)}};  // outside the truth's span: ignored
  const TrajectoryEval e = evaluate_trajectory(est, truth);
  EXPECT_EQ(e.poses, 2);
  EXPECT_NEAR(e.rmse_m, std::sqrt((0.09 + 0.16) / 2.0), 1e-12);
  EXPECT_NEAR(e.max_m, 0.4, 1e-12);
}

}  // namespace
}  // namespace parkmap
