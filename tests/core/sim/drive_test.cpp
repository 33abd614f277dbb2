#include "core/sim/drive.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

DrivePath rectangle(double w, double h, double speed, bool loop = true) {
  DrivePath p;
  p.waypoints = {{{0, 0}, speed}, {{w, 0}, speed}, {{w, h}, speed}, {{0, h}, speed}};
  p.turn_radius_m = 4.0;
  p.loop = loop;
  return p;
}

TEST(Drive, LoopLengthIsThePerimeterWithRoundedCorners) {
  const Drive d(rectangle(40, 20, 2.0));
  // Each 90 deg corner replaces 2 r of straight by an arc of pi r / 2.
  EXPECT_NEAR(d.length_m(), 120.0 - 4.0 * (8.0 - kPi * 2.0), 1e-9);
  // Starts where the arc round the first waypoint ends, heading along the first side.
  const Pose2 start = d.pose_at_distance(0.0);
  EXPECT_NEAR(start.x, 4.0, 1e-9);
  EXPECT_NEAR(start.y, 0.0, 1e-9);
  EXPECT_NEAR(start.theta, 0.0, 1e-9);
  // The middle of the second corner's arc: 45 deg, r (1 - 1/sqrt 2) inside the corner.
  const Pose2 mid = d.pose_at_distance(32.0 + kPi);
  EXPECT_NEAR(mid.theta, kPi / 4, 1e-9);
  EXPECT_NEAR(mid.x, 36.0 + 4.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(mid.y, 4.0 - 4.0 / std::sqrt(2.0), 1e-9);
}

TEST(Drive, PoseIsContinuousAndHeadingFollowsTheTangent) {
  const Drive d(rectangle(30, 15, 2.5));
  Pose2 prev = d.pose_at_distance(0.0);
  const double ds = 0.01;
  for (double s = ds; s <= d.length_m() + 1e-9; s += ds) {
    const Pose2 p = d.pose_at_distance(s);
    const double step = std::hypot(p.x - prev.x, p.y - prev.y);
    EXPECT_NEAR(step, ds, 1e-6) << "s = " << s;
    EXPECT_LT(std::abs(angle_diff(p.theta, prev.theta)), ds / 4.0 + 1e-9) << "s = " << s;
    const double motion = std::atan2(p.y - prev.y, p.x - prev.x);
    EXPECT_LT(std::abs(angle_diff(motion, d.pose_at_distance(s - 0.5 * ds).theta)), ds / 4.0)
        << "s = " << s;
    prev = p;
  }
  // A loop closes on itself.
  const Pose2 end = d.pose_at_distance(d.length_m() - 1e-9), start = d.pose_at_distance(0.0);
  EXPECT_NEAR(end.x, start.x, 1e-6);
  EXPECT_NEAR(end.y, start.y, 1e-6);
}

TEST(Drive, SpeedRespectsLateralAndLongitudinalLimits) {
  DrivePath p = rectangle(40, 20, 4.0);
  p.max_lateral_accel_mps2 = 1.0;
  const Drive d(p);
  // Straight middles run at the waypoint speed; arcs at most sqrt(a r) = 2 m/s.
  EXPECT_NEAR(d.speed_at_distance(16.0), 4.0, 1e-9);
  EXPECT_LE(d.speed_at_distance(32.0 + kPi), 2.0 + 1e-9);
  const double ds = 0.05;
  for (double s = 0; s + ds < d.length_m(); s += ds) {
    const double v0 = d.speed_at_distance(s), v1 = d.speed_at_distance(s + ds);
    // dv/dt = v dv/ds = d(v^2 / 2)/ds
    EXPECT_LE(std::abs(v1 * v1 - v0 * v0) / (2 * ds), Drive::kMaxLongitudinalAccel_mps2 + 1e-3);
  }
}

TEST(Drive, TimeToDistanceRepeatsLoopsAndStopsAtTheEndOfAnOpenPath) {
  const Drive loop(rectangle(30, 15, 2.0));
  const double lap = loop.lap_duration_s();
  EXPECT_GT(lap, loop.length_m() / 2.0);  // never faster than the waypoint speed
  EXPECT_NEAR(loop.distance_at_time(lap), loop.length_m(), 1e-6);
  EXPECT_NEAR(loop.distance_at_time(lap + 3.0), loop.length_m() + loop.distance_at_time(3.0), 1e-6);
  // On the first straight (no corner in reach) the speed is constant.
  EXPECT_NEAR(loop.distance_at_time(2.0), 4.0, 1e-6);
  double prev = 0.0;
  for (double t = 0.01; t < lap; t += 0.01) {
    const double s = loop.distance_at_time(t);
    EXPECT_GT(s, prev);
    EXPECT_LE(s - prev, 0.01 * 2.0 + 1e-9);  // never above the planned speed
    prev = s;
  }
  DrivePath open = rectangle(30, 15, 2.0, false);
  const Drive o(open);
  EXPECT_NEAR(o.pose_at_distance(0.0).x, 0.0, 1e-12);
  EXPECT_NEAR(o.distance_at_time(1e6), o.length_m(), 1e-9);
  const Pose2 end = o.pose_at_time(1e6);
  EXPECT_NEAR(end.x, 0.0, 1e-9);
  EXPECT_NEAR(end.y, 15.0, 1e-9);
}

TEST(Drive, RejectsUTurnsAndCoincidentWaypoints) {
  DrivePath p;
  p.waypoints = {{{0, 0}, 2.0}, {{10, 0}, 2.0}, {{0, 0.5}, 2.0}};
  try {
    Drive d(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("path.waypoints[1]: turn sharper than 170"),
              std::string::npos)
        << e.what();
  }
  p.waypoints = {{{0, 0}, 2.0}, {{0, 0.05}, 2.0}, {{10, 0}, 2.0}};
  EXPECT_THROW(Drive{p}, InputError);
  p.waypoints = {{{0, 0}, 2.0}};
  EXPECT_THROW(Drive{p}, InputError);
}

}  // namespace
}  // namespace parkmap
