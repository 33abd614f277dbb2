// GPS fixes placed in the world frame for the scene (issue 10): fixes made by moving the
// antenna's true positions into a rotated, shifted GPS frame come back onto the trajectory.
#include "app/studio/gps_overlay.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap::studio {
namespace {

// A quarter circle of radius 20 m driven at 2 m/s, one pose every 0.1 s.
SharedPath arc_path() {
  SharedPath path;
  for (int i = 0; i <= 160; ++i) {
    const double t = 0.1 * i, a = t * 2.0 / 20.0;
    path.push_back({t, Pose2(20.0 * std::sin(a), 20.0 * (1.0 - std::cos(a)), a)});
  }
  return path;
}

TEST(GpsOverlay, FixesLandOnTheAntennaPositions) {
  const SharedPath path = arc_path();
  const Eigen::Vector2d antenna(3.78, 0.5);
  const Pose2 world_to_gps(1200.0, -340.0, 0.7);  // the unknown frame difference
  std::vector<GpsFix> fixes;
  std::vector<Eigen::Vector2d> truth;
  // A fix every 0.2 s, half-way between two poses (interpolated), plus one outside the run.
  for (int k = 0; k < 80; ++k) {
    const double t = 0.05 + 0.2 * k;
    const double a = t * 2.0 / 20.0;
    const Pose2 robot(20.0 * std::sin(a), 20.0 * (1.0 - std::cos(a)), a);
    const Eigen::Vector2d w = robot.transform(antenna);
    truth.push_back(w);
    const Eigen::Vector2d g = world_to_gps.transform(w);
    fixes.push_back({t, g.x(), g.y()});
  }
  fixes.push_back({500.0, 0.0, 0.0});  // after the trajectory: not matched
  const GpsOverlay o = align_gps(path, fixes, antenna);
  ASSERT_EQ(o.fixes_world.size(), truth.size());
  double worst = 0.0;
  for (size_t i = 0; i < truth.size(); ++i)
    worst = std::max(worst, (o.fixes_world[i] - truth[i]).norm());
  // Linear interpolation between poses 0.1 s apart on a 20 m arc: millimetres.
  EXPECT_LT(worst, 0.01);
  EXPECT_LT(o.rmse_m, 0.01);
}

TEST(GpsOverlay, TooFewFixesOrNoTrajectoryGiveNothing) {
  const SharedPath path = arc_path();
  const std::vector<GpsFix> two = {{1.0, 5.0, 5.0}, {2.0, 6.0, 5.0}};
  EXPECT_TRUE(align_gps(path, two, Eigen::Vector2d::Zero()).fixes_world.empty());
  const std::vector<GpsFix> many = {{1.0, 0, 0}, {2.0, 1, 0}, {3.0, 2, 0}, {4.0, 3, 0}};
  EXPECT_TRUE(align_gps(SharedPath{}, many, Eigen::Vector2d::Zero()).fixes_world.empty());
  EXPECT_EQ(align_gps(path, many, Eigen::Vector2d::Zero()).fixes_world.size(), 4u);
}

}  // namespace
}  // namespace parkmap::studio
