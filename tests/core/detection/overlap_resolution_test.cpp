#include "core/detection/overlap_resolution.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

VehicleHypothesis accepted(double x, double y, double theta, double support, int no_return = 0) {
  VehicleHypothesis h;
  h.box = OrientedBox{Pose2(x, y, theta), 4.0, 2.0};
  h.support = support;
  h.score = 5.0;
  h.no_return_beams = no_return;
  h.accepted = true;
  return h;
}

TEST(BoxOverlap, IsEquationTwosSimilarity) {
  const OrientedBox a{Pose2(0, 0, 0), 4.0, 2.0};
  EXPECT_NEAR(box_overlap(a, a), 1.0, 1e-9);
  // Shifted by half its length: the intersection is 2 x 2 = 4 of areas 8 + 8.
  EXPECT_NEAR(box_overlap(a, OrientedBox{Pose2(2, 0, 0), 4.0, 2.0}), 0.5, 1e-9);
  EXPECT_EQ(box_overlap(a, OrientedBox{Pose2(10, 0, 0), 4.0, 2.0}), 0.0);
  // Crossed at the same centre: the 2 x 2 square in the middle.
  EXPECT_NEAR(box_overlap(a, OrientedBox{Pose2(0, 0, kPi / 2), 4.0, 2.0}), 0.5, 1e-9);
}

TEST(RejectOverlapping, KeepsTheBetterSupportedOfTwo) {
  std::vector<VehicleHypothesis> h = {accepted(0, 0, 0, 0.3), accepted(1, 0, 0, 0.6),
                                      accepted(10, 0, 0, 0.2)};
  reject_overlapping(h, GatingOptions{});
  EXPECT_FALSE(h[0].accepted);
  EXPECT_EQ(h[0].reason, RejectReason::kOverlapsBetter);
  EXPECT_TRUE(h[1].accepted);
  EXPECT_TRUE(h[2].accepted);  // overlaps nothing
}

TEST(RejectOverlapping, FreeSpaceDecidesBeforeSupport) {
  // The better supported one spans 3 more no-return beams (the empty bay beside a car).
  std::vector<VehicleHypothesis> h = {accepted(0, 0, 0, 0.6, 3), accepted(1, 0, 0, 0.3, 0)};
  reject_overlapping(h, GatingOptions{});
  EXPECT_FALSE(h[0].accepted);
  EXPECT_EQ(h[0].reason, RejectReason::kOverlapsBetter);
  EXPECT_TRUE(h[1].accepted);
  // One beam more is within the margin (2): support decides again.
  h = {accepted(0, 0, 0, 0.6, 1), accepted(1, 0, 0, 0.3, 0)};
  reject_overlapping(h, GatingOptions{});
  EXPECT_TRUE(h[0].accepted);
  EXPECT_FALSE(h[1].accepted);
}

TEST(RejectOverlapping, ACentreInViewBeatsOneOutOfView) {
  // The two readings of an L cut by the field of view beside the scanner (angled bays): the one
  // centred behind the scanner (out of view) loses although it is as well supported.
  std::vector<VehicleHypothesis> h = {accepted(-0.8, 4.5, -0.52, 0.17),
                                      accepted(1.0, 4.9, 1.05, 0.165)};
  h[0].centre_in_view = false;
  reject_overlapping(h, GatingOptions{});
  EXPECT_FALSE(h[0].accepted);
  EXPECT_EQ(h[0].reason, RejectReason::kOverlapsBetter);
  EXPECT_TRUE(h[1].accepted);
  // Switched off: within the ambiguity margin, neither is trusted (as before).
  GatingOptions off;
  off.prefer_centre_in_view = false;
  h = {accepted(-0.8, 4.5, -0.52, 0.17), accepted(1.0, 4.9, 1.05, 0.165)};
  h[0].centre_in_view = false;
  reject_overlapping(h, off);
  EXPECT_FALSE(h[0].accepted);
  EXPECT_EQ(h[0].reason, RejectReason::kAmbiguous);
  EXPECT_FALSE(h[1].accepted);
  // Both out of view: support decides.
  h = {accepted(-0.8, 4.5, -0.52, 0.3), accepted(-1.0, 4.9, 1.05, 0.1)};
  h[0].centre_in_view = h[1].centre_in_view = false;
  reject_overlapping(h, GatingOptions{});
  EXPECT_TRUE(h[0].accepted);
  EXPECT_FALSE(h[1].accepted);
}

TEST(RejectOverlapping, MaximumTotalSupportNotGreedy) {
  // B overlaps both A and C, which do not overlap each other: A + C (1.0) beats B (0.7) although
  // B alone is the best supported.
  std::vector<VehicleHypothesis> h = {accepted(0, 0, 0, 0.5), accepted(2.5, 0, 0, 0.7),
                                      accepted(5, 0, 0, 0.5)};
  reject_overlapping(h, GatingOptions{});
  EXPECT_TRUE(h[0].accepted);
  EXPECT_FALSE(h[1].accepted);
  EXPECT_EQ(h[1].reason, RejectReason::kOverlapsBetter);
  EXPECT_TRUE(h[2].accepted);
}

TEST(RejectOverlapping, NearlyEqualReadingsOfTheSameSegmentsAreAmbiguous) {
  // Within ambiguity_margin (10 %) of each other: neither is trusted.
  std::vector<VehicleHypothesis> h = {accepted(0, 0, 0, 0.60), accepted(0.5, 0.5, kPi / 2, 0.57)};
  reject_overlapping(h, GatingOptions{});
  EXPECT_FALSE(h[0].accepted);
  EXPECT_EQ(h[0].reason, RejectReason::kAmbiguous);
  EXPECT_FALSE(h[1].accepted);
  EXPECT_EQ(h[1].reason, RejectReason::kOverlapsBetter);
  GatingOptions lax;
  lax.ambiguity_margin = 0.0;
  h = {accepted(0, 0, 0, 0.60), accepted(0.5, 0.5, kPi / 2, 0.57)};
  reject_overlapping(h, lax);
  EXPECT_TRUE(h[0].accepted);
}

TEST(RejectOverlapping, RejectedHypothesesAreLeftAlone) {
  std::vector<VehicleHypothesis> h = {accepted(0, 0, 0, 0.3), accepted(1, 0, 0, 0.6)};
  h[1].accepted = false;
  h[1].reason = RejectReason::kSeenThrough;
  reject_overlapping(h, GatingOptions{});
  EXPECT_TRUE(h[0].accepted);
  EXPECT_EQ(h[1].reason, RejectReason::kSeenThrough);
}

}  // namespace
}  // namespace parkmap
