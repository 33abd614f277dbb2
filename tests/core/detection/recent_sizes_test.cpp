#include "core/detection/recent_sizes.h"

#include <gtest/gtest.h>

#include "tests/core/detection/accepted_hypothesis_helpers.h"

namespace parkmap {
namespace {

// A 5.8 x 2.1 m van along world x, its near end at x = 3 and near long side at y = 1, seen
// from the origin; the sensor then drives 1 m along x and sees only its near end.
const OrientedBox kVan{Pose2(5.9, 2.05, 0.0), 5.8, 2.1};
constexpr double kMinLength_m = 3.6;

// The car-length box a later scan from `sensor` gives the van: the model's 4.5 x 1.8 m from its
// seen end and side, in that sensor's frame.
OrientedBox model_box_from(const Pose2& sensor) {
  const OrientedBox world{Pose2(5.25, 1.9, 0.0), 4.5, 1.8};
  return {sensor.inverse() * world.pose, world.length_m, world.width_m};
}

TEST(RecentSizes, AVanMeasuredAMomentAgoKeepsItsLength) {
  RecentSizes r{StructureOptions{}};
  r.add(test::one_accepted(kVan, true, true), Pose2(0.0, 0.0, 0.0), kMinLength_m);
  const Pose2 later(1.0, 0.0, 0.1);
  const RecentSizes::Sizes s = r.sizes_of(model_box_from(later), later);
  ASSERT_TRUE(s.length_m);
  EXPECT_DOUBLE_EQ(*s.length_m, 5.8);
  ASSERT_TRUE(s.width_m);
  EXPECT_DOUBLE_EQ(*s.width_m, 2.1);
}

TEST(RecentSizes, AVehicleMeasuredScanAfterScanIsOneBoxWithTheMedianOfItsViews) {
  RecentSizes r{StructureOptions{}};
  const double lengths[] = {5.7, 6.1, 5.8, 5.75, 5.9};
  for (int i = 0; i < 5; ++i) {
    // Each view measures the van from its near end, a few centimetres apart.
    const double l = lengths[i];
    const Pose2 sensor(0.2 * i, 0.0, 0.0);
    const Pose2 world(3.0 + 0.5 * l + 0.01 * i, 2.05, 0.0);
    r.add(test::one_accepted({sensor.inverse() * world, l, 2.1}, true, false), sensor,
          kMinLength_m);
  }
  EXPECT_EQ(r.size(), 1);
  const Pose2 later(1.0, 0.0, 0.0);
  const RecentSizes::Sizes s = r.sizes_of(model_box_from(later), later);
  ASSERT_TRUE(s.length_m);
  EXPECT_DOUBLE_EQ(*s.length_m, 5.8);
  EXPECT_FALSE(s.width_m);
}

TEST(RecentSizes, OnlyWhatWasMeasuredUpToATrueEndIsRemembered) {
  RecentSizes r{StructureOptions{}};
  r.add(test::one_accepted(kVan, false, true), Pose2(0.0, 0.0, 0.0), kMinLength_m);
  const Pose2 later(1.0, 0.0, 0.0);
  RecentSizes::Sizes s = r.sizes_of(model_box_from(later), later);
  EXPECT_FALSE(s.length_m);
  EXPECT_TRUE(s.width_m);
  // A length at the refinement's lower clamp is no measurement.
  RecentSizes clamped{StructureOptions{}};
  clamped.add(test::one_accepted(OrientedBox{Pose2(4.8, 2.05, 0.0), 3.6, 2.1}, true, false),
              Pose2(0.0, 0.0, 0.0), kMinLength_m);
  EXPECT_TRUE(clamped.empty());
}

TEST(RecentSizes, ANeighbourOrAnotherAxisIsNotThisVehicle) {
  RecentSizes r{StructureOptions{}};
  // The van's neighbour 2.6 m further across, and a box across the axis at the same end.
  const OrientedBox neighbour{Pose2(5.9, 4.65, 0.0), 5.8, 2.1};
  const OrientedBox turned{Pose2(4.05, 3.9, 0.5 * kPi), 5.8, 2.1};
  Detection d = test::one_accepted(neighbour, true, true);
  d.hypotheses.push_back(test::one_accepted(turned, true, true).hypotheses[0]);
  r.add(d, Pose2(0.0, 0.0, 0.0), kMinLength_m);
  const Pose2 later(1.0, 0.0, 0.0);
  const RecentSizes::Sizes s = r.sizes_of(model_box_from(later), later);
  EXPECT_FALSE(s.length_m);
  EXPECT_FALSE(s.width_m);
}

TEST(RecentSizes, ForgetsWhatIsOutOfRangeAndIsOffAtZero) {
  StructureOptions o;
  o.context_radius_m = 10.0;
  RecentSizes r(o);
  r.add(test::one_accepted(kVan, true, true), Pose2(0.0, 0.0, 0.0), kMinLength_m);
  r.add(Detection{}, Pose2(30.0, 0.0, 0.0), kMinLength_m);
  EXPECT_TRUE(r.empty());
  o.recent_size_end_m = 0.0;
  RecentSizes off(o);
  off.add(test::one_accepted(kVan, true, true), Pose2(0.0, 0.0, 0.0), kMinLength_m);
  EXPECT_TRUE(off.empty());
}

}  // namespace
}  // namespace parkmap
