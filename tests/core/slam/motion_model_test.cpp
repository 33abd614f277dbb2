#include "core/slam/motion_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

struct Moments {
  double mx = 0, my = 0, mt = 0, vx = 0, vy = 0, vt = 0;
};

template <class F>
Moments sample_moments(int n, F draw) {
  Moments m;
  std::vector<Pose2> s;
  for (int i = 0; i < n; ++i) s.push_back(draw());
  for (const auto& p : s) {
    m.mx += p.x / n;
    m.my += p.y / n;
    m.mt += p.theta / n;
  }
  for (const auto& p : s) {
    m.vx += (p.x - m.mx) * (p.x - m.mx) / (n - 1);
    m.vy += (p.y - m.my) * (p.y - m.my) / (n - 1);
    m.vt += (p.theta - m.mt) * (p.theta - m.mt) / (n - 1);
  }
  return m;
}

TEST(MotionModel, SamplesAreCentredOnTheOdometryWithTheModelledSpread) {
  SlamOptions o;
  o.odom_noise_trans_per_m = 0.1;
  o.odom_noise_rot_per_rad = 0.0;
  o.odom_noise_rot_per_m = 0.0;
  Rng rng(3);
  const Pose2 start(1.0, 2.0, kPi / 2);
  const Pose2 delta(2.0, 0.0, 0.0);  // 2 m straight ahead: the robot faces +y
  const Moments m =
      sample_moments(20000, [&] { return sample_odometry_motion(start, delta, o, rng); });
  EXPECT_NEAR(m.mx, 1.0, 0.01);
  EXPECT_NEAR(m.my, 4.0, 0.01);
  EXPECT_NEAR(m.mt, kPi / 2, 1e-9);
  // Only translation noise: variance 0.1^2 per metre, over 2 m, along the heading (y).
  EXPECT_NEAR(std::sqrt(m.vy), 0.1 * std::sqrt(2.0), 0.005);
  EXPECT_NEAR(std::sqrt(m.vx), 0.0, 1e-9);
}

TEST(MotionModel, RotationNoiseGrowsWithTurnAndDistance) {
  SlamOptions o;
  o.odom_noise_trans_per_m = 0.0;
  o.odom_noise_rot_per_rad = 0.1;
  o.odom_noise_rot_per_m = 0.0;
  Rng rng(5);
  const Pose2 turn(0.0, 0.0, 1.0);  // turn on the spot by 1 rad
  const Moments m = sample_moments(20000, [&] { return sample_odometry_motion({}, turn, o, rng); });
  EXPECT_NEAR(m.mt, 1.0, 0.005);
  EXPECT_NEAR(std::sqrt(m.vt), 0.1, 0.005);  // rot2 = 1 rad, rot1 = 0
  EXPECT_NEAR(m.mx, 0.0, 1e-12);

  o.odom_noise_rot_per_rad = 0.0;
  o.odom_noise_rot_per_m = 0.02;
  const Pose2 straight(1.0, 0.0, 0.0);
  const Moments s =
      sample_moments(20000, [&] { return sample_odometry_motion({}, straight, o, rng); });
  // Heading variance 0.02^2 per metre, split over the two rotations; half of it (rot1) swings
  // the 1 m step sideways.
  EXPECT_NEAR(std::sqrt(s.vt), 0.02, 0.001);
  EXPECT_NEAR(std::sqrt(s.vy), 0.02 / std::sqrt(2.0), 0.001);
}

TEST(MotionModel, ReversingIsANegativeTranslationAndStandingStillHasNoNoise) {
  SlamOptions o;  // default noise
  Rng rng(1);
  const Pose2 back(-1.0, 0.0, 0.0);
  const Moments m = sample_moments(5000, [&] { return sample_odometry_motion({}, back, o, rng); });
  EXPECT_NEAR(m.mx, -1.0, 0.01);
  EXPECT_NEAR(m.mt, 0.0, 0.01);  // not a half turn
  const Pose2 p(3.0, -1.0, 0.3);
  const Pose2 same = sample_odometry_motion(p, Pose2(), o, rng);
  EXPECT_DOUBLE_EQ(same.x, p.x);
  EXPECT_DOUBLE_EQ(same.y, p.y);
  EXPECT_DOUBLE_EQ(same.theta, p.theta);
}

TEST(MotionModel, RandomWalkHasTheConfiguredSpreadAroundThePose) {
  SlamOptions o;
  o.random_walk_trans_m = 0.3;
  o.random_walk_rot_rad = 0.05;
  Rng rng(2);
  const Moments m = sample_moments(20000, [&] { return sample_random_walk({}, o, rng); });
  EXPECT_NEAR(m.mx, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(m.vx), 0.3, 0.01);
  EXPECT_NEAR(std::sqrt(m.vy), 0.3, 0.01);
  EXPECT_NEAR(std::sqrt(m.vt), 0.05, 0.002);
}

}  // namespace
}  // namespace parkmap
