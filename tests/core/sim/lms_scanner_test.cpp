#include "core/sim/lms_scanner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

SimOptions quiet() {
  SimOptions o;
  o.noiseless_scanner();
  o.kerb_hit_prob = 1.0;
  return o;
}

Scene wall_at_x(double x) {
  Scene s;
  s.walls.push_back({{{x, -200.0}, {x, 200.0}}});
  return s;
}

TEST(LmsScanner, BeamGeometryAndTimingOfTheLms2xx) {
  SimOptions o;
  const LmsScanner one(o);
  EXPECT_EQ(one.beams(), 181);
  EXPECT_NEAR(one.angle_min_rad(), -kPi / 2, 1e-12);
  EXPECT_NEAR(one.angle_increment_rad(), deg2rad(1.0), 1e-12);
  EXPECT_NEAR(one.scan_period_s(), 1.0 / 75.0, 1e-12);
  // Beam 180 (+90 deg) comes half a mirror turn after beam 0.
  EXPECT_NEAR(one.beam_offset_s(180) - one.beam_offset_s(0), 0.5 / 75.0, 1e-12);
  o.resolution_deg = 0.5;
  const LmsScanner half(o);
  EXPECT_EQ(half.beams(), 361);
  EXPECT_EQ(half.revolutions_per_scan(), 2);
  EXPECT_NEAR(half.scan_period_s(), 2.0 / 75.0, 1e-12);
  // Interlaced: odd beams come from the second revolution, one mirror turn later.
  EXPECT_NEAR(half.beam_offset_s(1) - half.beam_offset_s(0), 1.0 / 75.0 + 0.5 / 360.0 / 75.0,
              1e-12);
  EXPECT_LT(half.beam_offset_s(2), half.beam_offset_s(1));
}

TEST(LmsScanner, RejectsResolutionsTheDeviceDoesNotHave) {
  SimOptions o;
  o.resolution_deg = 0.3;
  try {
    LmsScanner s(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("resolution_deg"), std::string::npos);
  }
  o.resolution_deg = 0.25;
  EXPECT_THROW(LmsScanner{o}, InputError);  // 0.25 deg needs fov 100
  o.fov_deg = 100.0;
  EXPECT_EQ(LmsScanner(o).beams(), 401);
}

TEST(LmsScanner, NoiselessScanOfAWallGivesExactRangesAndNoReturnBeyondMaxRange) {
  const SimOptions o = quiet();
  const LmsScanner lms(o);
  const RayCaster world(wall_at_x(5.0));
  SimRandom rng(1);
  const LaserScan scan = lms.scan(world, Pose2{}, Pose2{}, 12.5, nullptr, rng);
  EXPECT_EQ(scan.t_s, 12.5);
  ASSERT_EQ(scan.size(), 181);
  int valid = 0;
  for (int i = 0; i < scan.size(); ++i) {
    const double a = scan.angle(i);
    const double expect = std::abs(a) < kPi / 2 - 1e-9 ? 5.0 / std::cos(a) : 1e9;
    if (expect < o.max_range_m) {
      ASSERT_TRUE(scan.is_valid(i)) << i;
      EXPECT_NEAR(scan.ranges_m[i], expect, 1e-5) << i;
      ++valid;
    } else {
      EXPECT_FALSE(scan.is_valid(i)) << i;
      EXPECT_EQ(scan.ranges_m[i], static_cast<float>(o.max_range_m));
    }
  }
  // acos(5/30) = 80.4 deg: beams -80..80 see the wall.
  EXPECT_EQ(valid, 161);
}

TEST(LmsScanner, MotionDuringTheScanCastsEachBeamFromItsOwnPose) {
  const LmsScanner lms(quiet());
  const RayCaster world(wall_at_x(10.0));
  SimRandom rng(1);
  // The sensor moves 1 m towards the wall during the scan (75 m/s, to make it visible).
  const LaserScan scan = lms.scan(world, Pose2(0, 0, 0), Pose2(1, 0, 0), 0.0, nullptr, rng);
  for (int i = 30; i <= 150; i += 10) {
    const double x = lms.beam_offset_s(i) / lms.scan_period_s();
    EXPECT_NEAR(scan.ranges_m[i], (10.0 - x) / std::cos(scan.angle(i)), 1e-5) << i;
  }
  EXPECT_GT(scan.ranges_m[60], scan.ranges_m[120]);  // same |angle|, later beam, nearer
}

TEST(LmsScanner, RangeNoiseHasTheConfiguredSigma) {
  SimOptions o = quiet();
  o.range_noise_sigma_m = 0.02;
  const LmsScanner lms(o);
  const RayCaster world(wall_at_x(5.0));
  SimRandom rng(7);
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    const LaserScan scan = lms.scan(world, Pose2{}, Pose2{}, 0.0, nullptr, rng);
    for (int i = 60; i <= 120; ++i) {
      const double e = scan.ranges_m[i] - 5.0 / std::cos(scan.angle(i));
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.001);
  EXPECT_NEAR(sd, 0.02, 0.001);
}

TEST(LmsScanner, QuantisesToTheRangeResolution) {
  SimOptions o = quiet();
  o.range_resolution_m = 0.01;
  const LmsScanner lms(o);
  SimRandom rng(1);
  const LaserScan scan =
      lms.scan(RayCaster(wall_at_x(5.123456)), Pose2{}, Pose2{}, 0.0, nullptr, rng);
  EXPECT_NEAR(scan.ranges_m[90], 5.12, 1e-6);
  for (int i = 20; i < 160; ++i) {
    EXPECT_NEAR(scan.ranges_m[i] * 100.0, std::round(scan.ranges_m[i] * 100.0), 1e-3);
  }
}

Scene car_ahead(bool dark) {
  Scene s;
  SceneCar car;
  car.box = {Pose2(8.0, 0.0, kPi / 2), 6.0, 2.0};  // broadside, 6 m long across the view
  car.dark = dark;
  car.outline = rounded_outline(car.box, 0.0);
  s.cars.push_back(car);
  return s;
}

TEST(LmsScanner, DarkPaintDropsBeamsWithTheConfiguredProbability) {
  SimOptions o = quiet();
  o.dark_dropout_normal = 0.3;
  o.dark_dropout_grazing = 0.3;  // flat, so the expectation is 0.3 whatever the incidence
  const LmsScanner lms(o);
  SimRandom rng(3);
  int dark_lost = 0, dark_beams = 0, light_lost = 0;
  const RayCaster dark_world(car_ahead(true)), light_world(car_ahead(false));
  for (int k = 0; k < 100; ++k) {
    const LaserScan d = lms.scan(dark_world, Pose2{}, Pose2{}, 0.0, nullptr, rng);
    const LaserScan l = lms.scan(light_world, Pose2{}, Pose2{}, 0.0, nullptr, rng);
    for (int i = 75; i <= 105; ++i) {  // +-15 deg: all on the face 7 m ahead (half length 3 m)
      ++dark_beams;
      dark_lost += d.is_valid(i) ? 0 : 1;
      light_lost += l.is_valid(i) ? 0 : 1;
    }
  }
  EXPECT_NEAR(static_cast<double>(dark_lost) / dark_beams, 0.3, 0.03);
  EXPECT_EQ(light_lost, 0);
}

TEST(LmsScanner, DarkDropoutsGrowTowardsGrazingIncidence) {
  SimOptions o = quiet();
  o.dark_dropout_normal = 0.0;
  o.dark_dropout_grazing = 1.0;
  const LmsScanner lms(o);
  SimRandom rng(5);
  // Long dark car along the x axis, 2 m to the left: incidence grows with the bearing.
  Scene s;
  SceneCar car;
  car.box = {Pose2(0.0, 3.0, 0.0), 40.0, 2.0};
  car.dark = true;
  car.outline = rounded_outline(car.box, 0.0);
  s.cars.push_back(car);
  const RayCaster world(s);
  int steep = 0, flat = 0;
  for (int k = 0; k < 200; ++k) {
    const LaserScan scan = lms.scan(world, Pose2{}, Pose2{}, 0.0, nullptr, rng);
    steep += scan.is_valid(180) ? 1 : 0;  // +90 deg: head-on, p = 0
    flat += scan.is_valid(110) ? 1 : 0;   // +20 deg: cos(70 deg) = 0.34, p = 0.66
  }
  EXPECT_EQ(steep, 200);
  EXPECT_NEAR(flat / 200.0, 0.34, 0.08);
}

TEST(LmsScanner, MixedPixelsAppearBetweenForegroundAndBackgroundAtEdges) {
  // A box in front of a wall: its edges are depth jumps of 10 m.
  Scene s = wall_at_x(20.0);
  SceneCar car;
  car.box = {Pose2(10.0, 0.0, 0.0), 2.0, 3.0};
  car.outline = rounded_outline(car.box, 0.0);
  s.cars.push_back(car);
  const RayCaster world(s);
  SimOptions o = quiet();
  o.resolution_deg = 0.5;
  o.beam_width_deg = 0.5;  // the footprint touches both neighbours' bearings: every edge mixes
  int mixed_on = 0, mixed_off = 0;
  for (double p : {1.0, 0.0}) {
    o.mixed_pixel_prob = p;
    const LmsScanner lms(o);
    SimRandom rng(11);
    for (int k = 0; k < 20; ++k) {
      // Shift the sensor sideways so the edges fall at different places in the footprint.
      const Pose2 at(0.0, 0.01 * k, 0.0);
      const LaserScan scan = lms.scan(world, at, at, 0.0, nullptr, rng);
      for (int i = 0; i < scan.size(); ++i) {
        if (!scan.is_valid(i)) continue;
        const Eigen::Vector2d q = at.transform(scan.point(i));
        const bool on_box = std::abs(q.x() - 9.0) < 1e-4 && std::abs(q.y()) <= 1.5 + 1e-6;
        const bool on_wall = std::abs(q.x() - 20.0) < 1e-4;
        if (on_box || on_wall) continue;
        EXPECT_GT(q.x(), 9.0);
        EXPECT_LT(q.x(), 20.0);
        (p > 0 ? mixed_on : mixed_off)++;
      }
    }
  }
  EXPECT_EQ(mixed_off, 0);
  EXPECT_GE(mixed_on, 20);  // about one per edge and scan (2 edges x 20 scans)
}

}  // namespace
}  // namespace parkmap
