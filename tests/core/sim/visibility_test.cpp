#include "core/sim/visibility.h"

#include <gtest/gtest.h>

#include "core/sim/lms_scanner.h"

namespace parkmap {
namespace {

TEST(Visibility, TwoAdjacentSidesMustEachBeHitOverHalfAMetre) {
  Scene s;
  const std::vector<OrientedBox> boxes = {
      {Pose2(8.0, 4.0, 0.0), 4.5, 1.8},    // ahead-left: rear and right side face the sensor
      {Pose2(12.0, -0.2, 0.0), 4.5, 1.8},  // straight ahead but hidden? no: see below
      {Pose2(-8.0, 0.0, 0.0), 4.5, 1.8},   // behind the scanner: never in view
  };
  // Keep only the first and the last in the scene; the middle one is checked separately.
  for (size_t i : {0u, 2u}) {
    SceneCar c;
    c.box = boxes[i];
    c.outline = rounded_outline(c.box, 0.0);
    s.cars.push_back(c);
  }
  SimOptions o;
  o.noiseless_scanner();
  const LmsScanner lms(o);
  SimRandom rng(1);
  const LaserScan scan = lms.scan(RayCaster(s), Pose2{}, Pose2{}, 0.0, nullptr, rng);
  const std::vector<OrientedBox> truth = {boxes[0], boxes[2]};
  const auto cov = side_coverage(scan, Pose2{}, truth);
  // Box 0 (centre (8, 4)): the -x face (x = 5.75) and the -y face (y = 3.1) are visible.
  EXPECT_GT(cov[0].extent_m[2], 0.5);
  EXPECT_GT(cov[0].extent_m[3], 0.5);
  EXPECT_EQ(cov[0].extent_m[0], 0.0);
  EXPECT_EQ(cov[0].extent_m[1], 0.0);
  EXPECT_TRUE(cov[0].two_sides(0.5));
  EXPECT_EQ(cov[1].points, 0);
  EXPECT_EQ(seen_vehicles(scan, Pose2{}, truth), (std::vector<bool>{true, false}));

  // Head-on, only the rear face is hit: one side is not "seen".
  Scene ahead;
  SceneCar c;
  c.box = boxes[1];
  c.outline = rounded_outline(c.box, 0.0);
  ahead.cars.push_back(c);
  const LaserScan scan2 = lms.scan(RayCaster(ahead), Pose2{}, Pose2{}, 0.0, nullptr, rng);
  const auto cov2 = side_coverage(scan2, Pose2{}, {boxes[1]});
  EXPECT_NEAR(cov2[0].extent_m[2], 1.8, 0.25);  // nearly the whole rear face
  EXPECT_FALSE(cov2[0].two_sides(0.5));
  // The same scan interpreted from a robot pose 1 m off: no points on the box at all.
  EXPECT_EQ(side_coverage(scan2, Pose2(0.0, 5.0, 0.0), {boxes[1]})[0].points, 0);
}

}  // namespace
}  // namespace parkmap
