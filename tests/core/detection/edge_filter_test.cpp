#include "core/detection/edge_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace parkmap {
namespace {

// A segment whose beams hit it every `spacing_m` (beam indices from 0).
Segment seg(double ax, double ay, double bx, double by, double spacing_m = 0.1) {
  Segment s;
  s.a = {ax, ay};
  s.b = {bx, by};
  s.first_beam = 0;
  s.last_beam = std::max(1, static_cast<int>(std::lround(s.length() / spacing_m)));
  return s;
}

// A hypothesis at (10, 0) with axis along y (the car points left): L = 4.5 along y.
const OrientedBox kCar{Pose2(10.0, 0.0, kPi / 2), 4.5, 1.8};
const OrientedBox kInner = kCar.scaled(0.8);  // |x - 10| <= 0.72, |y| <= 1.8
const OrientedBox kOuter = kCar.scaled(1.2);  // |x - 10| <= 1.08, |y| <= 2.7

TEST(ClipBetweenBoxes, ThroughTheMiddleGivesTwoPieces) {
  const auto p = clip_between_boxes(seg(10, -5, 10, 5), kInner, kOuter);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].a.y(), -2.7, 1e-9);
  EXPECT_NEAR(p[0].b.y(), -1.8, 1e-9);
  EXPECT_NEAR(p[1].a.y(), 1.8, 1e-9);
  EXPECT_NEAR(p[1].b.y(), 2.7, 1e-9);
}

TEST(ClipBetweenBoxes, InsideInnerOrOutsideOuterGivesNothing) {
  EXPECT_TRUE(clip_between_boxes(seg(9.9, -1, 9.9, 1), kInner, kOuter).empty());
  EXPECT_TRUE(clip_between_boxes(seg(12, -5, 12, 5), kInner, kOuter).empty());
  // On the near long side (x = 9.1): kept whole, cut at the outer box's ends.
  const auto p = clip_between_boxes(seg(9.1, -4, 9.1, 1), kInner, kOuter);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].a.y(), -2.7, 1e-9);
  EXPECT_NEAR(p[0].b.y(), 1.0, 1e-9);
}

TEST(FilterEdges, GrowsFromTheNearestSegmentThroughCloseEndpoints) {
  GatingOptions opt;
  opt.endpoint_join_m = 0.5;
  const std::vector<Segment> segs = {
      seg(9.1, -2.25, 9.1, 1.0),     // 0: near long side
      seg(9.1, -2.25, 10.9, -2.25),  // 1: near short side, shares the corner with 0
      seg(9.2, 1.3, 9.2, 2.2),       // 2: the rest of the long side after a 0.3 m dropout
      seg(10.95, 1.5, 10.95, 2.5),   // 3: between the boxes but not connected
      seg(3, 3, 4, 3),               // 4: far away
  };
  const FilteredEdges f = filter_edges(segs, kInner, kOuter, opt);
  // Seed: segment 0, whose endpoint (9.1, 1.0) is the nearest to the sensor.
  EXPECT_EQ(f.segments, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(f.pieces.size(), 3u);
  opt.endpoint_join_m = 0.2;  // the dropout is now too wide
  EXPECT_EQ(filter_edges(segs, kInner, kOuter, opt).segments.size(), 2u);
  EXPECT_TRUE(filter_edges({segs[4]}, kInner, kOuter, opt).segments.empty());
}

TEST(FilterEdges, SparseSegmentsAreNoEdges) {
  // The long side seen at grazing incidence: 3.25 m with a beam every 0.65 m (5 steps).
  const std::vector<Segment> segs = {seg(9.1, -2.25, 9.1, 1.0, 0.65), seg(9.1, -2.25, 10.9, -2.25)};
  EXPECT_NEAR(mean_point_spacing(segs[0]), 0.65, 1e-9);
  GatingOptions opt;
  opt.max_point_spacing_m = 0.45;
  EXPECT_EQ(filter_edges(segs, kInner, kOuter, opt).segments, (std::vector<int>{1}));
  opt.max_point_spacing_m = 0.7;
  EXPECT_EQ(filter_edges(segs, kInner, kOuter, opt).segments, (std::vector<int>{0, 1}));
  opt.max_point_spacing_m = 0.0;  // no limit
  EXPECT_EQ(filter_edges(segs, kInner, kOuter, opt).segments.size(), 2u);
  Segment unknown = segs[0];
  unknown.first_beam = unknown.last_beam = -1;
  EXPECT_EQ(mean_point_spacing(unknown), 0.0);
}

}  // namespace
}  // namespace parkmap
