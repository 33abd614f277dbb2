// The pose refinement's measured sizes (pose_refinement.h) through the detector: a van seen up to
// both ends measures its own length beyond the outer gating box (issue 19 part 2), a side whose
// line a wall continues is not measured long, and half the unseen gap beyond a true end is
// added.
#include "core/detection/pose_refinement.h"

#include <gtest/gtest.h>

#include "core/detection/vehicle_detector.h"
#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

// The accepted hypothesis whose centre lies within 1 m of `truth` (null if none).
const VehicleHypothesis* accepted_near(const Detection& d, const OrientedBox& truth) {
  for (const auto& h : d.hypotheses)
    if (h.accepted && (h.box.pose.translation() - truth.pose.translation()).norm() < 1.0) return &h;
  return nullptr;
}

Detection detect(const test::SyntheticWorld& w, const GatingOptions& gating,
                 const StructureOptions& structure = {}, int beams = 361) {
  VehicleDetector det(VehicleModelOptions{}, SegmentationOptions{}, HistogramOptions{}, gating,
                      structure);
  return det.detect(test::ray_cast(w, beams, -kPi / 2, kPi, 30.0, 0.0));
}

TEST(PoseRefinement, AVanSeenUpToBothEndsMeasuresItsOwnLength) {
  // A 6 m x 2.1 m van seen on its rear and its whole long side: both far ends are true ends.
  const OrientedBox van{Pose2(8.0, 4.0, -0.4), 5.8, 2.1};
  test::SyntheticWorld w;
  w.add_box(van);
  w.add_wall({20.0, -15.0}, {20.0, 25.0});  // far behind: the beams past the van's ends return
  const GatingOptions defaults;
  const Detection d_h = detect(w, defaults);
  const VehicleHypothesis* h = accepted_near(d_h, van);
  ASSERT_NE(h, nullptr);
  EXPECT_NEAR(h->box.length_m, 5.8, 0.2);
  EXPECT_TRUE(h->length_to_end);
  EXPECT_NEAR(h->box.width_m, 2.1, 0.2);
  EXPECT_NEAR((h->box.pose.translation() - van.pose.translation()).norm(), 0.0, 0.2);
  // The old clamp (the outer gating box, 1.2 x 4.5 m) cuts it short.
  GatingOptions clamped;
  clamped.max_measured_length_m = 0.0;
  const Detection d_c = detect(w, clamped);
  const VehicleHypothesis* c = accepted_near(d_c, van);
  ASSERT_NE(c, nullptr);
  EXPECT_LE(c->box.length_m, 1.2 * 4.5 + 1e-9);
  // ... and no length beyond the fleet's maximum.
  GatingOptions short_fleet;
  short_fleet.max_measured_length_m = 5.7;
  const Detection d_s = detect(w, short_fleet);
  const VehicleHypothesis* s = accepted_near(d_s, van);
  ASSERT_NE(s, nullptr);
  EXPECT_LE(s->box.length_m, 5.7 + 1e-9);
}

// The refined box of a car at (7, 3) along x seen on its near long side (y = 2.1, facing the
// sensor) and its rear (x = 4.75), its segments cut from the scan by hand: the long side's
// segment ends at the car's far end (x = 9.25), whatever lies beyond it.
OrientedBox refined_car_with_beyond(const Eigen::Vector2d& beyond_a,
                                    const Eigen::Vector2d& beyond_b,
                                    bool* length_to_end = nullptr) {
  const OrientedBox car{Pose2(7.0, 3.0, 0.0), 4.5, 1.8};
  test::SyntheticWorld w;
  w.add_box(car);
  w.add_wall(beyond_a, beyond_b);
  const LaserScan scan = test::ray_cast(w, 361, -kPi / 2, kPi, 30.0, 0.0);
  // The beams of the near long side (x in the car, y = 2.1) and of the rear (x = 4.75).
  Segment side, rear;
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.is_valid(i)) continue;
    const Eigen::Vector2d p = scan.point(i);
    const bool on_side = std::abs(p.y() - 2.1) < 1e-3 && p.x() <= 9.25 + 1e-6;
    const bool on_rear = std::abs(p.x() - 4.75) < 1e-3;
    if (!on_side && !on_rear) continue;
    Segment& s = on_side ? side : rear;
    if (s.first_beam < 0) s.first_beam = i, s.a = p;
    s.last_beam = i;
    s.b = p;
  }
  EXPECT_GT(side.length(), 3.5);
  EXPECT_GT(rear.length(), 1.0);
  const std::vector<Segment> segments{side, rear};
  VehicleHypothesis h;
  h.box = OrientedBox{Pose2(7.0, 3.0, 0.0), 4.5, 1.8};
  h.filtered_segments = {0, 1};
  h.filtered_pieces = segments;
  std::pair<bool, bool> to_end;
  const OrientedBox box =
      refine_vehicle_pose(h, segments, scan, VehicleModelOptions{}, GatingOptions{}, &to_end);
  if (length_to_end) *length_to_end = to_end.first;
  return box;
}

TEST(PoseRefinement, ASideAWallContinuesIsNotMeasuredLong) {
  // A wall running on along the side's line from the car's far end: the beams beyond the end hit
  // it on that line, so the end is not a true end and the length stays within the outer box.
  bool to_end = true;
  const OrientedBox walled = refined_car_with_beyond({9.25, 2.1}, {16.0, 2.1}, &to_end);
  EXPECT_FALSE(to_end);
  EXPECT_LE(walled.length_m, 1.2 * 4.5 + 1e-9);
  EXPECT_GE(walled.length_m, 4.5 - 1e-9);  // at least the model: the far end is not seen
  // A wall far behind the car instead: the end is true and the length measured.
  const OrientedBox free = refined_car_with_beyond({20.0, -15.0}, {20.0, 25.0}, &to_end);
  EXPECT_TRUE(to_end);
  EXPECT_NEAR(free.length_m, 4.5, 0.25);  // sharp corners here: the allowance overshoots
  // The same with the wall continuing the side, but made to look like a vehicle 1.5 m longer:
  // still not measured beyond the outer box.
  const OrientedBox longer = refined_car_with_beyond({9.25, 2.1}, {10.75, 2.1});
  EXPECT_LE(longer.length_m, 1.2 * 4.5 + 1e-9);
}

// A 5.8 m x 2.1 m van along x seen on its rear (x = 4.1, whole: both corners true ends, a wall
// far behind) and its near long side (y = 1.95), whose far part a post between it and the
// sensor hides: the length is not measured, the width is.
Detection van_with_hidden_far_end(const OrientedBox& van, const GatingOptions& gating) {
  test::SyntheticWorld w;
  w.add_box(van);
  // The rays to the long side beyond x = 7.6 pass y = 1.0 at x = 3.9-5.1.
  w.add_box(OrientedBox{Pose2(4.5, 1.0, 0.0), 1.4, 0.3});
  w.add_wall({20.0, -15.0}, {20.0, 25.0});
  return detect(w, gating);
}

TEST(PoseRefinement, AVanWideVehicleWhoseFarEndIsHiddenIsCentredAsAVan) {
  const OrientedBox van{Pose2(7.0, 3.0, 0.0), 5.8, 2.1};
  const GatingOptions defaults;  // van_min_width_m 2.0, van_length_m 5.8
  const Detection d = van_with_hidden_far_end(van, defaults);
  const VehicleHypothesis* h = accepted_near(d, van);
  ASSERT_NE(h, nullptr);
  EXPECT_FALSE(h->length_to_end);
  EXPECT_NEAR(h->box.width_m, 2.1, 0.2);
  EXPECT_GE(h->box.width_m, defaults.van_min_width_m);
  EXPECT_NEAR(h->box.length_m, 5.8, 1e-6);
  EXPECT_NEAR((h->box.pose.translation() - van.pose.translation()).norm(), 0.0, 0.2);
  // Off (the paper's one model size): half the 4.5 m model behind the rear, 0.65 m short.
  GatingOptions off;
  off.van_min_width_m = 0.0;
  const Detection d_off = van_with_hidden_far_end(van, off);
  const VehicleHypothesis* o = accepted_near(d_off, van);
  ASSERT_NE(o, nullptr);
  EXPECT_NEAR(o->box.length_m, 4.5, 1e-6);
  EXPECT_NEAR(van.pose.x - o->box.pose.x, 0.65, 0.2);
  // A car's width (1.8 m) in the same place keeps the model length.
  const OrientedBox car{Pose2(6.35, 2.8, 0.0), 4.5, 1.7};
  const Detection d_car = van_with_hidden_far_end(car, defaults);
  const VehicleHypothesis* c = accepted_near(d_car, car);
  ASSERT_NE(c, nullptr);
  EXPECT_LT(c->box.width_m, defaults.van_min_width_m);
  EXPECT_NEAR(c->box.length_m, 4.5, 1e-6);
}

TEST(PoseRefinement, HalfTheUnseenGapBeyondATrueEndIsAdded) {
  // A car far off and seen at a slant with coarse beams (1 deg): the last return on its long
  // side lies well before its corner, and the next beam passes beyond it.
  const OrientedBox car{Pose2(10.0, 2.0, -0.3), 4.6, 1.8};
  test::SyntheticWorld w;
  w.add_box(car);
  w.add_wall({20.0, -15.0}, {20.0, 25.0});  // far behind: the beams past the car's ends return
  GatingOptions none;
  none.end_gap_fraction = 0.0;
  const GatingOptions half;  // the default, 0.5
  const Detection d_a = detect(w, none, {}, 181);
  const VehicleHypothesis* a = accepted_near(d_a, car);
  const Detection d_b = detect(w, half, {}, 181);
  const VehicleHypothesis* b = accepted_near(d_b, car);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_GT(b->box.length_m, a->box.length_m + 0.05);
  EXPECT_LT(std::abs(b->box.length_m - 4.6), std::abs(a->box.length_m - 4.6));
}

}  // namespace
}  // namespace parkmap
