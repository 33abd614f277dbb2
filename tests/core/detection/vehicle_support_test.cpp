#include "core/detection/vehicle_support.h"

#include <gtest/gtest.h>

#include <tuple>

namespace parkmap {
namespace {

Segment seg(double ax, double ay, double bx, double by) {
  Segment s;
  s.a = {ax, ay};
  s.b = {bx, by};
  return s;
}

const VehicleModelOptions kCar;

TEST(VehicleSupport, IdealLShapeScoresOne) {
  EXPECT_NEAR(vehicle_support({seg(0, 0, 4.5, 0), seg(0, 0, 0, 1.8)}, kCar), 1.0, 1e-12);
  // Half of each side: a quarter.
  EXPECT_NEAR(vehicle_support({seg(0, 0, 2.25, 0), seg(0, 0, 0, 0.9)}, kCar), 0.25, 1e-12);
  // Parallel pieces add nothing; a third piece adds its pairs.
  EXPECT_NEAR(vehicle_support({seg(0, 0, 4.5, 0), seg(0, 1.8, 4.5, 1.8)}, kCar), 0.0, 1e-12);
  EXPECT_NEAR(vehicle_support({seg(0, 0, 4.5, 0), seg(0, 0, 0, 1.8), seg(4.5, 0, 4.5, 0.9)}, kCar),
              (4.5 * 1.8 + 4.5 * 0.9) / (4.5 * 1.8), 1e-12);
  EXPECT_EQ(vehicle_support({}, kCar), 0.0);
}

TEST(OneSideOnly, ByNearestAxis) {
  EXPECT_TRUE(one_side_only({seg(0, 0, 4, 0.5), seg(5, 0, 6, 0)}, 0.0));
  EXPECT_FALSE(one_side_only({seg(0, 0, 4, 0), seg(0, 0, 0.3, 1.0)}, 0.0));
  EXPECT_TRUE(one_side_only({}, 0.0));
}

TEST(OneSideOnly, APieceHalfwayBetweenTheSidesIsNeither) {
  // A 4.1 m chamfer along the axis and a 0.5 m facade stub at 45 deg to it (campus seed 1's
  // building corner): the paper's split makes the stub an end, the default tolerance neither.
  const std::vector<Segment> corner{seg(0, 0, 4.1, 0), seg(0, 0, -0.35, 0.35)};
  EXPECT_FALSE(one_side_only(corner, 0.0, 0.25 * kPi));
  EXPECT_TRUE(one_side_only(corner, 0.0, deg2rad(GatingOptions{}.side_tolerance_deg)));
  // A car's end 20 deg off the normal (a histogram cell off) is still an end.
  const std::vector<Segment> car{seg(0, 0, 4.1, 0), seg(0, 0, -0.6, 1.65)};
  EXPECT_FALSE(one_side_only(car, 0.0, deg2rad(GatingOptions{}.side_tolerance_deg)));
}

VehicleHypothesis hypothesis_at(const Pose2& pose) {
  VehicleHypothesis h;
  h.box = OrientedBox{pose, 4.5, 1.8};
  return h;
}

TEST(GateHypothesis, AcceptsAnLShapeAndNamesEachRejection) {
  GatingOptions opt;
  opt.support_threshold = 0.35;
  const Pose2 pose(10.0, 3.0, 0.0);  // facing sides y = 2.1 and x = 7.75
  auto h = hypothesis_at(pose);
  gate_hypothesis(h, LaserScan{}, {seg(12, 2.1, 7.75, 2.1), seg(7.75, 2.1, 7.75, 3.6)}, kCar, opt);
  EXPECT_TRUE(h.accepted);
  EXPECT_EQ(h.reason, RejectReason::kNone);
  EXPECT_NEAR(h.support, 4.25 * 1.5 / (4.5 * 1.8), 1e-9);
  EXPECT_EQ(h.filtered_segments.size(), 2u);
  EXPECT_NEAR(h.inner_box.length_m, 3.6, 1e-12);
  EXPECT_NEAR(h.outer_box.width_m, 2.16, 1e-12);

  h = hypothesis_at(pose);
  gate_hypothesis(h, LaserScan{}, {seg(3, 0, 4, 0)}, kCar, opt);
  EXPECT_FALSE(h.accepted);
  EXPECT_EQ(h.reason, RejectReason::kNoSegmentsBetweenBoxes);

  h = hypothesis_at(pose);  // a wall along the long side: the figs. 6-7 case
  gate_hypothesis(h, LaserScan{}, {seg(7, 2.1, 13, 2.1)}, kCar, opt);
  EXPECT_EQ(h.reason, RejectReason::kOneSideOnly);

  h = hypothesis_at(pose);  // a long side and a stub of the short side
  gate_hypothesis(h, LaserScan{}, {seg(12, 2.1, 7.75, 2.1), seg(7.75, 2.1, 7.75, 2.4)}, kCar, opt);
  EXPECT_EQ(h.reason, RejectReason::kSupportBelowThreshold);
  EXPECT_NEAR(h.support, 4.25 * 0.3 / (4.5 * 1.8), 1e-9);
}

TEST(GateHypothesis, SaysWhetherTheBoxCentreIsInTheFieldOfView) {
  LaserScan scan;  // 181 beams from -90 to +90 deg, no returns
  scan.angle_min_rad = -0.5 * kPi;
  scan.angle_increment_rad = kPi / 180.0;
  scan.ranges_m.assign(181, 30.0f);
  scan.mark_valid_by_range();
  for (const auto& [x, y, in_view] : {std::tuple{1.0, 4.9, true}, std::tuple{-0.8, 4.5, false},
                                      std::tuple{0.0, -5.0, true}, std::tuple{-3.0, 0.0, false}}) {
    auto h = hypothesis_at(Pose2(x, y, 0.0));
    h.centre_in_view = !in_view;
    gate_hypothesis(h, scan, {}, kCar, GatingOptions{});
    EXPECT_EQ(h.centre_in_view, in_view) << x << ", " << y;
  }
}

}  // namespace
}  // namespace parkmap
