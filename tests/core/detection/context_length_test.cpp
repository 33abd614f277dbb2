#include "core/detection/context_length.h"

#include <gtest/gtest.h>

#include <vector>

namespace parkmap {
namespace {

// A 4.5 x 1.8 m box along x, its near end x = 3 and its near long side y = 1 facing the sensor
// at the origin: centre (5.25, 1.9).
const OrientedBox kBox{Pose2(5.25, 1.9, 0.0), 4.5, 1.8};

std::vector<Eigen::Vector2d> line(Eigen::Vector2d a, Eigen::Vector2d b, double step_m) {
  std::vector<Eigen::Vector2d> out;
  const int n = static_cast<int>((b - a).norm() / step_m);
  for (int i = 0; i <= n; ++i) out.push_back(a + (b - a) * (double(i) / n));
  return out;
}

TEST(ContextLength, FacingTellsTheEndAndSideTowardsTheSensor) {
  EXPECT_EQ(facing(kBox).end, -1);
  EXPECT_EQ(facing(kBox).side, -1);
  // Beside the box (within its length): no end faces the sensor.
  EXPECT_EQ(facing(OrientedBox{Pose2(0.5, 3.0, 0.0), 4.5, 1.8}).end, 0);
}

TEST(ContextLength, TheSeenSideOfAVanIsMeasuredFromItsSeenEnd) {
  // Recent scans saw 5.6 m of the near side (0.1 m spacing, 4 cm off the line).
  const ContextPoints side(line({3.05, 1.04}, {8.6, 1.04}, 0.1));
  const StructureOptions o;
  EXPECT_NEAR(context_side_length_m(kBox, side, o), 5.6, 0.06);
  // Points beyond a gap wider than context_length_gap_m (the next car in line) do not count.
  auto two = line({3.05, 1.0}, {7.0, 1.0}, 0.1);
  const auto next = line({7.6, 1.0}, {11.0, 1.0}, 0.1);
  two.insert(two.end(), next.begin(), next.end());
  EXPECT_NEAR(context_side_length_m(kBox, ContextPoints(two), o), 4.0, 0.06);
  // The far long side (y = 2.8) and points before the seen end are not the seen side.
  auto other = line({3.0, 2.8}, {8.6, 2.8}, 0.1);
  const auto before = line({0.0, 1.0}, {2.9, 1.0}, 0.1);
  other.insert(other.end(), before.begin(), before.end());
  EXPECT_EQ(context_side_length_m(kBox, ContextPoints(other), o), 0.0);
}

TEST(ContextLength, LengthensAnUnmeasuredLengthKeepingTheSeenEnd) {
  const ContextPoints side(line({3.05, 1.0}, {8.6, 1.0}, 0.1));
  const GatingOptions gating;
  const StructureOptions o;
  VehicleHypothesis h;
  h.box = kBox;
  h.accepted = true;
  ASSERT_TRUE(lengthen_from_context(h, side, gating, o));
  EXPECT_NEAR(h.box.length_m, 5.6 + gating.corner_allowance_m, 0.06);
  EXPECT_NEAR(h.box.pose.x - 0.5 * h.box.length_m, 3.0, 1e-9);  // the seen end stays
  EXPECT_NEAR(h.box.pose.y, 1.9, 1e-9);
  EXPECT_FALSE(h.length_to_end);  // a lower bound still
  // Never beyond the fleet's largest measured length.
  const ContextPoints wall(line({3.05, 1.0}, {20.0, 1.0}, 0.1));
  VehicleHypothesis w;
  w.box = kBox;
  w.accepted = true;
  ASSERT_TRUE(lengthen_from_context(w, wall, gating, o));
  EXPECT_DOUBLE_EQ(w.box.length_m, gating.max_measured_length_m);
  // A length measured up to a true end, a side no longer than the box, or the option off: kept.
  VehicleHypothesis measured = h;
  measured.box = kBox;
  measured.length_to_end = true;
  EXPECT_FALSE(lengthen_from_context(measured, side, gating, o));
  VehicleHypothesis short_side;
  short_side.box = kBox;
  short_side.accepted = true;
  EXPECT_FALSE(lengthen_from_context(short_side, ContextPoints(line({3.05, 1.0}, {6.5, 1.0}, 0.1)),
                                     gating, o));
  StructureOptions off;
  off.context_length_gap_m = 0.0;
  VehicleHypothesis unchanged;
  unchanged.box = kBox;
  unchanged.accepted = true;
  EXPECT_FALSE(lengthen_from_context(unchanged, side, gating, off));
  EXPECT_DOUBLE_EQ(unchanged.box.length_m, 4.5);
}

TEST(ContextLength, WithLengthFromSeenEndShortensToo) {
  const OrientedBox b = with_length_from_seen_end(kBox, 3.6);
  EXPECT_NEAR(b.pose.x - 0.5 * b.length_m, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(b.width_m, 1.8);
}

}  // namespace
}  // namespace parkmap
