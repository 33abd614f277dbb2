#include "core/detection/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace parkmap {
namespace {

Segment seg(double ax, double ay, double bx, double by) {
  Segment s;
  s.a = {ax, ay};
  s.b = {bx, by};
  return s;
}

const VehicleModelOptions kCar;  // 4.5 x 1.8

TEST(SideWeights, SentenceRatioByDefaultPrintedFormulaOnRequest) {
  EXPECT_DOUBLE_EQ(side_prior(SideKind::kLength, kCar, false), 4.5 / 6.3);
  EXPECT_DOUBLE_EQ(side_prior(SideKind::kWidth, kCar, false), 1.8 / 6.3);
  EXPECT_DOUBLE_EQ(side_prior(SideKind::kLength, kCar, true), 1.8 / 6.3);
  EXPECT_DOUBLE_EQ(side_prior(SideKind::kWidth, kCar, true), 4.5 / 6.3);
}

// A car with axis along x centred at (10, 3): its right length side y = 2.1 (x in 7.75..12.25)
// faces the sensor at the origin; so does its rear width side x = 7.75 (y in 2.1..3.9).
const Pose2 kPose(10.0, 3.0, 0.0);

SideMismatch mismatch(const Segment& s, const Pose2& pose, SideKind kind) {
  return side_mismatch(s, pose, kind, kCar);
}

TEST(SideMismatch, SegmentOnTheFacingSideCostsNothingWhereverItSlides) {
  for (const auto& [s, kind] : {std::pair{seg(8, 2.1, 10, 2.1), SideKind::kLength},
                                std::pair{seg(10, 2.1, 12, 2.1), SideKind::kLength},
                                std::pair{seg(7.75, 2.5, 7.75, 3.5), SideKind::kWidth}}) {
    const SideMismatch m = mismatch(s, kPose, kind);
    EXPECT_TRUE(m.visible);
    EXPECT_NEAR(m.offset_sq, 0.0, 1e-12);
    EXPECT_NEAR(m.overhang_sq, 0.0, 1e-12);
  }
}

TEST(SideMismatch, OffsetAndOverhangAreMeanSquaredEndpointDistances) {
  // 0.2 m in front of the side: both endpoints 0.2 m off.
  EXPECT_NEAR(mismatch(seg(8, 1.9, 10, 1.9), kPose, SideKind::kLength).offset_sq, 0.04, 1e-12);
  // One endpoint 0.75 m beyond the side's end (x = 13 > 12.25), the other on the side.
  const SideMismatch over = mismatch(seg(10, 2.1, 13, 2.1), kPose, SideKind::kLength);
  EXPECT_NEAR(over.overhang_sq, 0.5 * 0.75 * 0.75, 1e-12);
  EXPECT_NEAR(over.offset_sq, 0.0, 1e-12);
  // The far side (y = 3.9) is hidden: a segment there is 1.8 m from the facing side.
  EXPECT_NEAR(mismatch(seg(8, 3.9, 10, 3.9), kPose, SideKind::kLength).offset_sq, 1.8 * 1.8, 1e-12);
}

TEST(SideMismatch, SideNotVisibleFromInsideItsSlab) {
  // Sensor level with the car (|y| < l/2 in the car frame): its length sides are edge-on.
  const Pose2 level(10.0, 0.5, 0.0);
  EXPECT_FALSE(mismatch(seg(8, -0.4, 10, -0.4), level, SideKind::kLength).visible);
  EXPECT_TRUE(mismatch(seg(7.75, 0, 7.75, 1), level, SideKind::kWidth).visible);
}

TEST(PseudoGaussian, CombinesOffsetOverhangAndOrientation) {
  HistogramOptions o;
  o.sigma_distance_m = 0.1;
  o.sigma_overhang_m = 0.3;
  o.sigma_angle_rad = 0.1;
  // Tilted by 0.05 rad about its midpoint on the side: endpoints 1 m from the middle move by
  // sin(0.05) each.
  const double t = 0.05, h = std::sin(t);
  const Segment s = seg(9.0 - std::cos(t), 2.1 - h, 9.0 + std::cos(t), 2.1 + h);
  const double expected = std::exp(-h * h / (2 * 0.01) - t * t / (2 * 0.01));
  EXPECT_NEAR(pseudo_gaussian(s, kPose, SideKind::kLength, kCar, o), expected, 1e-9);
  // Overhanging by 0.6 m at one end: mean squared overhang 0.18, spread 0.3.
  EXPECT_NEAR(pseudo_gaussian(seg(9, 2.1, 12.85, 2.1), kPose, SideKind::kLength, kCar, o),
              std::exp(-0.18 / (2 * 0.09)), 1e-9);
  // Perpendicular kind: orientation is 90 deg off, G is negligible.
  EXPECT_LT(pseudo_gaussian(s, kPose, SideKind::kWidth, kCar, o), 1e-50);
}

TEST(LogFactor, ZeroWhenIncompatibleAndLogPriorOverEpsWhenPerfect) {
  HistogramOptions o;
  const double eps = o.negligible_probability;
  const Segment s = seg(8, 2.1, 12, 2.1);
  EXPECT_NEAR(log_factor(s, kPose, kCar, o), std::log(4.5 / 6.3 / eps), 1e-9);
  EXPECT_EQ(log_factor(s, Pose2(10.0, 6.0, 0.0), kCar, o), 0.0);
  EXPECT_EQ(log_factor(s, Pose2(10.0, 3.0, 0.7), kCar, o), 0.0);
  o.prior_printed_formula = true;
  EXPECT_NEAR(log_factor(s, kPose, kCar, o), std::log(1.8 / 6.3 / eps), 1e-9);
}

}  // namespace
}  // namespace parkmap
