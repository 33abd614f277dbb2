// The pose graph (core/graph/pose_graph.h) on problems with known solutions.
#include "core/graph/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

Eigen::Matrix3d diag(double xy_var, double theta_var) {
  return Eigen::Vector3d(xy_var, xy_var, theta_var).asDiagonal();
}

TEST(PoseGraph, CostIsTheWhitenedSquaredResidual) {
  PoseGraph g;
  const int a = g.add_pose(Pose2());
  const int b = g.add_pose(Pose2(1.1, 0.0, 0.0));
  g.add_motion(a, b, Pose2(1.0, 0.0, 0.0), diag(0.01, 0.01));  // 0.1 m off at 0.1 m std
  EXPECT_NEAR(g.cost(), 1.0, 1e-12);
  g.set_pose(b, Pose2(1.0, 0.0, 0.2));  // 0.2 rad off at 0.1 rad std
  EXPECT_NEAR(g.cost(), 4.0, 1e-12);
}

TEST(PoseGraph, ALoopOfExactMotionsComesBackFromAPerturbedStart) {
  // A 10 m square driven counter-clockwise, the last motion closing onto the first pose.
  const Pose2 truth[4] = {Pose2(0, 0, 0), Pose2(10, 0, kPi / 2), Pose2(10, 10, kPi),
                          Pose2(0, 10, -kPi / 2)};
  PoseGraph g;
  for (int i = 0; i < 4; ++i)
    g.add_pose(Pose2(truth[i].x + 0.3 * i, truth[i].y - 0.2 * i, truth[i].theta + 0.05 * i));
  g.fix_pose(0);
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    g.add_motion(i, j, truth[i].between(truth[j]), diag(0.01, 0.001));
  }
  const PoseGraphSolveReport r = g.solve({});
  ASSERT_TRUE(r.usable);
  EXPECT_LT(r.final_cost, 1e-10);
  EXPECT_GT(r.initial_cost, 1.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(g.pose(i).x, truth[i].x, 1e-6) << i;
    EXPECT_NEAR(g.pose(i).y, truth[i].y, 1e-6) << i;
    EXPECT_NEAR(angle_diff(g.pose(i).theta, truth[i].theta), 0.0, 1e-6) << i;
  }
}

TEST(PoseGraph, TwoMeasurementsOfOneMotionAreWeightedByTheirInformation) {
  PoseGraph g;
  const int a = g.add_pose(Pose2());
  const int b = g.add_pose(Pose2(0.5, 0.3, 0.1));
  g.fix_pose(a);
  g.add_motion(a, b, Pose2(1.0, 0.0, 0.0), diag(0.01, 0.01));
  g.add_motion(a, b, Pose2(1.2, 0.0, 0.0), diag(0.04, 0.01));
  ASSERT_TRUE(g.solve({}).usable);
  // (1.0 / 0.01 + 1.2 / 0.04) / (1 / 0.01 + 1 / 0.04)
  EXPECT_NEAR(g.pose(b).x, 1.04, 1e-6);
  EXPECT_NEAR(g.pose(b).y, 0.0, 1e-6);
  EXPECT_NEAR(g.pose(a).x, 0.0, 0.0);  // fixed
}

TEST(PoseGraph, HuberLossBoundsAnOutliersPull) {
  auto solve = [](double huber) {
    PoseGraph g;
    const int a = g.add_pose(Pose2());
    const int b = g.add_pose(Pose2(1.0, 0.0, 0.0));
    g.fix_pose(a);
    for (int k = 0; k < 4; ++k) g.add_motion(a, b, Pose2(1.0, 0.0, 0.0), diag(0.01, 0.01), huber);
    g.add_motion(a, b, Pose2(3.0, 0.0, 0.0), diag(0.01, 0.01), huber);  // 20 std off
    EXPECT_TRUE(g.solve({}).usable);
    return g.pose(b).x;
  };
  // Least squares: the mean (to Levenberg-Marquardt's damping and the solve's tolerance).
  EXPECT_NEAR(solve(0.0), 1.4, 1e-4);
  // Huber (k = 2 std): the outlier pulls with at most 2 std's force against 4 inliers, i.e.
  // 4 (x - 1) / 0.1 = 2: x = 1.05.
  EXPECT_NEAR(solve(2.0), 1.05, 1e-4);
}

TEST(PoseGraph, AVehicleSeenFromTwoPosesIsPlacedAndItsAxisComparedModuloPi) {
  PoseGraph g;
  const int a = g.add_pose(Pose2());
  const int b = g.add_pose(Pose2(2.0, 0.0, kPi / 2));
  g.fix_pose(a);
  g.fix_pose(b);
  const Pose2 sensor(0.5, 0.0, 0.0);
  const Pose2 truth(4.0, 3.0, 0.3);
  const int v = g.add_vehicle(Pose2(3.0, 2.0, 0.0));
  const Pose2 za = (g.pose(a) * sensor).between(truth);
  const Pose2 zb = (g.pose(b) * sensor).between(truth);
  g.add_observation(a, v, sensor, Eigen::Vector3d(za.x, za.y, za.theta), diag(0.01, 0.01));
  // The second sees the axis from the other end (theta + pi): the same vehicle.
  g.add_observation(b, v, sensor, Eigen::Vector3d(zb.x, zb.y, zb.theta + kPi), diag(0.01, 0.01));
  ASSERT_TRUE(g.solve({}).usable);
  EXPECT_NEAR(g.vehicle(v).x, truth.x, 1e-6);
  EXPECT_NEAR(g.vehicle(v).y, truth.y, 1e-6);
  EXPECT_NEAR(axis_diff(g.vehicle(v).theta, truth.theta), 0.0, 1e-6);
  EXPECT_LT(g.cost(), 1e-10);
}

TEST(PoseGraph, TheCalibrationTakesUpAScaleErrorThatVehiclesReveal) {
  // Odometry 5 % long over a 20 m straight drive; a vehicle seen from the start and the end
  // tells the true length.
  PoseGraph g;
  const int n = 11;
  for (int i = 0; i < n; ++i) g.add_pose(Pose2(2.0 * 1.05 * i, 0.0, 0.0));
  g.fix_pose(0);
  for (int i = 0; i + 1 < n; ++i)
    g.add_motion(i, i + 1, Pose2(2.0 * 1.05, 0.0, 0.0), diag(0.02 * 0.02, 1e-4), 0.0, true);
  const int v = g.add_vehicle(Pose2(10.0, 5.0, 0.0));
  const Pose2 truth(10.0, 5.0, 0.0);
  for (int i : {0, n - 1}) {
    const Pose2 z = Pose2(2.0 * i, 0.0, 0.0).between(truth);
    g.add_observation(i, v, Pose2(), Eigen::Vector3d(z.x, z.y, z.theta), diag(1e-4, 1e-4));
  }
  g.enable_calibration(Eigen::Vector3d(0.1, 0.1, 0.01));
  ASSERT_TRUE(g.solve({}).usable);
  EXPECT_NEAR(g.calibration()(0), 0.05, 0.005);
  EXPECT_NEAR(g.pose(n - 1).x, 20.0, 0.05);
}

}  // namespace
}  // namespace parkmap
