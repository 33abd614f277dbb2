#include "core/detection/vehicle_detector.h"

#include <gtest/gtest.h>

#include "core/detection/pose_histogram.h"
#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

VehicleDetector make_detector() {
  return VehicleDetector(VehicleModelOptions{}, SegmentationOptions{}, HistogramOptions{},
                         GatingOptions{}, StructureOptions{});
}

const VehicleHypothesis* accepted_near(const Detection& d, const OrientedBox& car, double tol_m,
                                       double tol_rad) {
  for (const auto& h : d.hypotheses) {
    if (!h.accepted) continue;
    if ((h.box.pose.translation() - car.pose.translation()).norm() > tol_m) continue;
    if (std::abs(axis_diff(h.box.pose.theta, car.pose.theta)) > tol_rad) continue;
    return &h;
  }
  return nullptr;
}

TEST(VehicleDetector, OneCarSeenOnTwoSidesIsAccepted) {
  const OrientedBox car{Pose2(8.0, 4.0, -0.6), 4.5, 1.8};
  test::SyntheticWorld w;
  w.add_box(car);
  VehicleDetector det = make_detector();
  const Detection d = det.detect(test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.01));
  EXPECT_EQ(d.segments.size(), 2u);
  ASSERT_EQ(d.accepted_count(), 1);
  const VehicleHypothesis* h = accepted_near(d, car, 0.15, 0.05);
  ASSERT_NE(h, nullptr);
  EXPECT_GT(h->support, 0.5);
  EXPECT_EQ(h->filtered_segments.size(), 2u);
  EXPECT_EQ(d.hypotheses.front().score, h->score);  // the best peak is the car
}

TEST(VehicleDetector, WallPieceIsAStageOneHypothesisRejectedAsOneSided) {
  // The figs. 6-7 effect: a 3 m wall looks like a vehicle's long side to stage 1.
  test::SyntheticWorld w;
  w.add_wall({6, -1.0}, {6, 2.0});
  VehicleDetector det = make_detector();
  const Detection d = det.detect(test::ray_cast(w));
  ASSERT_FALSE(d.hypotheses.empty());
  EXPECT_EQ(d.accepted_count(), 0);
  for (const auto& h : d.hypotheses) EXPECT_EQ(h.reason, RejectReason::kOneSideOnly);
}

TEST(VehicleDetector, RowOfCarsInFrontOfAWall) {
  // Three cars parked perpendicular to a wall, ahead-left of the sensor: the nearest is seen on
  // its front and its whole side, the others on their front and a part of their side (the
  // nearer car hides the rest). The wall and the collinear car fronts must not pass stage 2,
  // and nothing passes with a wrong pose.
  test::SyntheticWorld w;
  std::vector<OrientedBox> cars;
  for (int i = 0; i < 3; ++i) {
    cars.push_back(OrientedBox{Pose2(2.0 + 3.0 * i, 7.0, kPi / 2), 4.5, 1.8});
    w.add_box(cars.back());
  }
  w.add_wall({-12, 10.0}, {15, 10.0});
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.01);
  VehicleDetector det = make_detector();
  const Detection d = det.detect(scan);
  EXPECT_NE(accepted_near(d, cars[0], 0.2, 0.05), nullptr);
  EXPECT_NE(accepted_near(d, cars[1], 0.4, 0.1), nullptr);
  for (const auto& h : d.hypotheses) {
    if (!h.accepted) continue;
    bool near_a_car = false;
    for (const auto& c : cars) near_a_car = near_a_car || accepted_near(d, c, 0.4, 0.14) == &h;
    EXPECT_TRUE(near_a_car) << h.box.pose.x << " " << h.box.pose.y;
  }
}

TEST(VehicleDetector, PillarsAreNotVehicles) {
  test::SyntheticWorld w;
  for (int i = 0; i < 4; ++i) w.add_box(OrientedBox{Pose2(6.0, -6.0 + 4.0 * i, 0.0), 0.6, 0.6});
  VehicleDetector det = make_detector();
  EXPECT_EQ(det.detect(test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.01)).accepted_count(), 0);
}

TEST(VehicleDetector, SameScanSameResultAndHistogramOnRequest) {
  test::SyntheticWorld w1, w2;
  w1.add_box(OrientedBox{Pose2(8.0, -3.0, -0.5), 4.5, 1.8});
  w2.add_box(OrientedBox{Pose2(5.0, 5.0, 1.2), 4.5, 1.8});
  w2.add_wall({10, -5}, {10, -2});
  const LaserScan s1 = test::ray_cast(w1), s2 = test::ray_cast(w2);
  VehicleDetector det = make_detector();
  const Detection a = det.detect(s1);
  det.detect(s2);
  det.set_keep_histogram(true);
  const Detection b = det.detect(s1);
  ASSERT_EQ(a.hypotheses.size(), b.hypotheses.size());
  for (size_t i = 0; i < a.hypotheses.size(); ++i) {
    EXPECT_EQ(a.hypotheses[i].box.pose.x, b.hypotheses[i].box.pose.x);
    EXPECT_EQ(a.hypotheses[i].score, b.hypotheses[i].score);
    EXPECT_EQ(a.hypotheses[i].accepted, b.hypotheses[i].accepted);
  }
  EXPECT_EQ(a.histogram, nullptr);
  ASSERT_NE(b.histogram, nullptr);
  ASSERT_FALSE(b.hypotheses.empty());
  EXPECT_FLOAT_EQ(b.histogram->value_at(b.hypotheses[0].box.pose),
                  static_cast<float>(b.hypotheses[0].score));
}

}  // namespace
}  // namespace parkmap
