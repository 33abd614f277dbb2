#include "core/detection/detection_eval.h"

#include <gtest/gtest.h>

#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

TEST(VehiclesInSensorFrame, AppliesRobotAndMountingPoseAndKeepsAxesModuloPi) {
  // Robot at (10, 5) heading +y, scanner 0.5 m ahead of it: a car 4.5 m further along +y with
  // its axis along world x lies straight ahead, its axis across the view.
  const auto v = vehicles_in_sensor_frame({OrientedBox{Pose2(10.0, 10.0, 0.0), 4.2, 1.7}},
                                          Pose2(10.0, 5.0, kPi / 2), Pose2(0.5, 0.0, 0.0));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NEAR(v[0].pose.x, 4.5, 1e-9);
  EXPECT_NEAR(v[0].pose.y, 0.0, 1e-9);
  EXPECT_NEAR(v[0].pose.theta, kPi / 2, 1e-9);  // -pi/2 is the same axis, stored in (-pi/2, pi/2]
  EXPECT_EQ(v[0].length_m, 4.2);
  EXPECT_EQ(v[0].width_m, 1.7);
}

TEST(SeenVehicles, TwoAdjacentSidesDenselyHit) {
  const OrientedBox corner_on{Pose2(8.0, 4.0, -0.6), 4.5, 1.8};  // long and short side visible
  test::SyntheticWorld w;
  w.add_box(corner_on);
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.01);
  EXPECT_EQ(seen_vehicles(scan, {corner_on}, DetectionMatchOptions{}), std::vector<bool>{true});
  // Straight ahead, pointing at the sensor: only the near short side is hit.
  const OrientedBox head_on{Pose2(10.0, 0.0, 0.0), 4.5, 1.8};
  test::SyntheticWorld w2;
  w2.add_box(head_on);
  EXPECT_EQ(seen_vehicles(test::ray_cast(w2), {head_on}, DetectionMatchOptions{}),
            std::vector<bool>{false});
  // Far away at 1 deg resolution the hits on the short side lie ~0.4 m apart: not covered.
  const OrientedBox far{Pose2(24.0, 7.0, -0.5), 4.5, 1.8};
  test::SyntheticWorld w3;
  w3.add_box(far);
  const LaserScan coarse = test::ray_cast(w3, 181);
  EXPECT_EQ(seen_vehicles(coarse, {far}, DetectionMatchOptions{}), std::vector<bool>{false});
  DetectionMatchOptions any_spacing;
  any_spacing.max_hit_spacing_m = 10.0;
  EXPECT_EQ(seen_vehicles(coarse, {far}, any_spacing), std::vector<bool>{true});
}

TEST(AccumulateDetection, CountsPerStageOneToOneWithinTolerances) {
  const OrientedBox car{Pose2(8.0, 4.0, -0.6), 4.5, 1.8};
  const OrientedBox unseen{Pose2(-8.0, 4.0, 0.0), 4.5, 1.8};  // behind the sensor
  test::SyntheticWorld w;
  w.add_box(car);
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.01);
  auto hyp = [](double x, double y, double theta, bool accepted) {
    VehicleHypothesis h;
    h.box = OrientedBox{Pose2(x, y, theta), 4.5, 1.8};
    h.peak_pose = h.box.pose;
    h.accepted = accepted;
    return h;
  };
  Detection d;
  d.hypotheses = {hyp(8.2, 4.1, -0.6 + deg2rad(2.0), true),  // matches car: 0.224 m, 2 deg
                  hyp(8.1, 4.0, -0.6, true),                 // second match of the same car
                  hyp(8.0, 4.0, -0.6 + kPi / 2, true),       // right centre, wrong axis
                  hyp(-8.0, 4.3, kPi, false)};               // stage 1 only: the unseen car
  d.hypotheses[0].peak_pose = Pose2(9.0, 4.0, -0.6);         // its peak is 1 m off
  DetectionEval e;
  DetectionErrors errors;
  accumulate_detection(scan, d, {car, unseen}, DetectionMatchOptions{}, e, &errors);
  EXPECT_EQ(e.scans, 1);
  // Stage 1 judges the peaks: hypothesis 1 matches the car (0.1 m), 3 the unseen car.
  EXPECT_EQ(e.stage1.hypotheses, 4);
  EXPECT_EQ(e.stage1.matched, 2);
  EXPECT_EQ(e.stage1.seen, 1);
  EXPECT_EQ(e.stage1.seen_matched, 1);
  EXPECT_NEAR(e.stage1.mean_centre_err_m(), 0.2, 1e-9);  // (0.1 + 0.3) / 2
  // Stage 2: three accepted, one match (the nearest, 0.1 m), two false.
  EXPECT_EQ(e.stage2.hypotheses, 3);
  EXPECT_EQ(e.stage2.matched, 1);
  EXPECT_NEAR(e.stage2.precision(), 1.0 / 3.0, 1e-12);
  EXPECT_EQ(e.stage2.recall(), 1.0);
  EXPECT_NEAR(e.stage2.mean_centre_err_m(), 0.1, 1e-9);
  EXPECT_NEAR(e.stage2.mean_axis_err_rad(), 0.0, 1e-9);
  EXPECT_TRUE(errors.missed.empty());
  EXPECT_EQ(errors.false_accepted, (std::vector<int>{0, 2}));
  // Of the two, the duplicate lies on the car; the box across it has 40 % of its area in it.
  EXPECT_EQ(e.stage2.on_vehicle, 1);
  EXPECT_NEAR(e.stage2.precision_not_structure(), 2.0 / 3.0, 1e-12);
  // The one match, by the hypothesis' index in the Detection and the vehicle's.
  EXPECT_EQ(errors.matched, (std::vector<std::pair<int, int>>{{1, 0}}));
  // Without hypotheses the seen car is a miss.
  DetectionEval none;
  DetectionErrors missed;
  accumulate_detection(scan, Detection{}, {car, unseen}, DetectionMatchOptions{}, none, &missed);
  EXPECT_EQ(none.stage2.recall(), 0.0);
  EXPECT_EQ(none.stage2.precision(), 1.0);  // nothing claimed
  EXPECT_EQ(missed.missed, (std::vector<int>{0}));
}

TEST(AccumulateDetection, AVanPlacedOffAlongItIsOnAVehicleAWallBoxIsNot) {
  // A 5.8 m van seen from its end: a car-length box from that end lies 0.65 m off its centre
  // along it (no match within 0.4 m) but wholly on it; a box on a wall 10 m away is structure.
  const OrientedBox van{Pose2(8.0, 0.0, 0.0), 5.8, 2.1};
  test::SyntheticWorld w;
  w.add_box(van);
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.01);
  auto accepted = [](const OrientedBox& box) {
    VehicleHypothesis h;
    h.box = box;
    h.peak_pose = box.pose;
    h.accepted = true;
    return h;
  };
  Detection d;
  d.hypotheses = {accepted({Pose2(8.0 - 0.65, 0.0, 0.0), 4.5, 1.8}),
                  accepted({Pose2(3.0, 10.0, 0.0), 4.5, 1.8})};
  DetectionEval e;
  accumulate_detection(scan, d, {van}, DetectionMatchOptions{}, e);
  EXPECT_EQ(e.stage2.hypotheses, 2);
  EXPECT_EQ(e.stage2.matched, 0);
  EXPECT_EQ(e.stage2.on_vehicle, 1);
  EXPECT_EQ(e.stage2.precision(), 0.0);
  EXPECT_EQ(e.stage2.precision_not_structure(), 0.5);
  // Pooled counts add up.
  StageStats sum = e.stage2;
  sum += e.stage2;
  EXPECT_EQ(sum.on_vehicle, 2);
}

}  // namespace
}  // namespace parkmap
