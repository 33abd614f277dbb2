#include "core/detection/inside_seen.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

// A 4.5 x 1.8 m box centred at (6, 0.9) along x: its side facing the sensor (at the origin) is
// y = 0, its short side facing it x = 3.75.
const OrientedBox kBox{Pose2(6.0, 0.9, 0.0), 4.5, 1.8};

std::vector<Eigen::Vector2d> line(Eigen::Vector2d a, Eigen::Vector2d b, int n) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) out.push_back(a + (b - a) * (i / (n - 1.0)));
  return out;
}

TEST(InsideSeen, ACarsOwnSidesFromOtherViewpointsAreNotInside) {
  // A 3.9 x 1.6 car whose near corner is the box's: its far sides, seen from elsewhere, lie
  // 1.6 m and 3.9 m behind the near ones, i.e. beyond the margin.
  std::vector<Eigen::Vector2d> seen = line({3.75, 1.6}, {7.65, 1.6}, 40);
  const auto rear = line({7.65, 0.0}, {7.65, 1.6}, 16);
  seen.insert(seen.end(), rear.begin(), rear.end());
  EXPECT_EQ(points_inside(kBox, seen, StructureOptions{}), 0);
}

TEST(InsideSeen, ABenchsFarFaceIsInside) {
  // A 4 m x 0.4 m bench along the near side: its far face, seen from the other side, is 0.4 m
  // behind the face this scan saw.
  const auto far_face = line({4.0, 0.4}, {7.8, 0.4}, 40);
  EXPECT_GE(points_inside(kBox, far_face, StructureOptions{}), 30);
  Detection d;
  VehicleHypothesis h;
  h.box = kBox;
  h.accepted = true;
  d.hypotheses.push_back(h);
  reject_by_context(d, far_face, 1.2, StructureOptions{});
  EXPECT_FALSE(d.hypotheses[0].accepted);
  EXPECT_EQ(d.hypotheses[0].reason, RejectReason::kInsideSeen);
  // Disabled, nothing changes.
  d.hypotheses[0] = h;
  StructureOptions off;
  off.max_points_inside = -1;
  reject_by_context(d, far_face, 1.2, off);
  EXPECT_TRUE(d.hypotheses[0].accepted);
}

TEST(InsideSeen, ThePointsOfTheSeenFacesThemselvesAreNotInside) {
  // The near faces with range noise of a few centimetres.
  auto near = line({3.75, 0.05}, {8.25, 0.05}, 45);
  const auto end = line({3.8, 0.0}, {3.8, 1.8}, 18);
  near.insert(near.end(), end.begin(), end.end());
  EXPECT_EQ(points_inside(kBox, near, StructureOptions{}), 0);
}

}  // namespace
}  // namespace parkmap
