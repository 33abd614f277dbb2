#include "core/scanmatch/distance_grid.h"

#include <gtest/gtest.h>

#include <random>

namespace parkmap {
namespace {

TEST(DistanceGrid, CellsHoldTheDistanceToTheNearestSegmentAndItsIndex) {
  DistanceGrid g(0.05, 0.3, 4, 2);
  const std::vector<SurfacePolyline> outline = {{{1.0, 1.0}, {3.0, 1.5}, {3.2, 3.0}},
                                                {{-1.0, 2.0}}};
  const Pose2 pose(0.3, -0.2, 0.4);
  g.insert(outline, pose);
  ASSERT_EQ(g.segments().size(), 6u);  // edges cut into pieces of at most 1 m: 3 + 2, and the point
  const Eigen::Vector2d o = g.origin_m();
  int near = 0;
  for (int iy = 0; iy < g.height(); ++iy)
    for (int ix = 0; ix < g.width(); ++ix) {
      const Eigen::Vector2d c = o + (Eigen::Vector2d(ix, iy) + Eigen::Vector2d(0.5, 0.5)) * 0.05;
      double best = 1e9;
      for (const Segment& s : g.segments())
        best = std::min(best, point_segment_distance(c, s.a, s.b));
      if (best >= 0.3 - 1e-3) {
        if (best > 0.3 + 1e-3) {
          ASSERT_EQ(g.value(ix, iy), DistanceGrid::kFar);
        }
        continue;
      }
      ++near;
      ASSERT_NEAR(g.distance_m(ix, iy), best, 0.3 / 254.0) << ix << " " << iy;
      const auto& s = g.segments()[static_cast<size_t>(g.nearest_segment(ix, iy))];
      // The nearest one, up to the byte quantisation (the first inserted wins a tie).
      ASSERT_NEAR(point_segment_distance(c, s.a, s.b), best, 0.3 / 254.0);
    }
  EXPECT_GT(near, 1000);
  // The segments are in the world frame.
  EXPECT_NEAR((g.segments()[0].a - pose.transform({1.0, 1.0})).norm(), 0.0, 1e-12);
}

TEST(DistanceGrid, CoarseLevelsBoundTheFineCellsOfTheirDoubledWindow) {
  DistanceGrid g(0.05, 0.3, 4, 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 3; ++k) {
    SurfacePolyline line;
    for (int i = 0; i < 5; ++i) line.emplace_back(u(rng) + 10.0 * k, u(rng));
    g.insert({line}, Pose2());  // grows twice
  }
  for (int l = 1; l < g.levels(); ++l) {
    const int f = g.level_factor(l);
    for (int cy = -1; cy <= g.height() / f; ++cy)
      for (int cx = -1; cx <= g.width() / f; ++cx) {
        uint8_t m = DistanceGrid::kFar;
        for (int y = cy * f; y < cy * f + 2 * f; ++y)
          for (int x = cx * f; x < cx * f + 2 * f; ++x) m = std::min(m, g.value(x, y));
        ASSERT_EQ(g.level_value(l, cx, cy), m) << l << " " << cx << " " << cy;
      }
  }
}

// Reserved for the scans to come, the grid does not grow as they are inserted, and holds the
// same distances at every world cell as one grown scan by scan.
TEST(DistanceGrid, AReservedGridHoldsTheSameCellsWithoutGrowing) {
  const std::vector<SurfacePolyline> a = {{{1.0, 1.0}, {3.0, 1.5}}},
                                     b = {{{-6.0, 4.0}, {-5.0, 7.0}}};
  DistanceGrid grown(0.05, 0.3, 4, 2), reserved(0.05, 0.3, 4, 2);
  grown.insert(a, Pose2());
  grown.insert(b, Pose2());
  reserved.reserve({-6.0, 1.0}, {3.0, 7.0});
  const int w = reserved.width(), h = reserved.height();
  reserved.insert(a, Pose2());
  reserved.insert(b, Pose2());
  EXPECT_EQ(reserved.width(), w);
  EXPECT_EQ(reserved.height(), h);
  const Eigen::Vector2i shift =
      ((reserved.origin_m() - grown.origin_m()) / 0.05).array().round().cast<int>();
  int compared = 0;
  for (int iy = 0; iy < reserved.height(); ++iy)
    for (int ix = 0; ix < reserved.width(); ++ix) {
      const int gx = ix + shift.x(), gy = iy + shift.y();
      if (gx < 0 || gy < 0 || gx >= grown.width() || gy >= grown.height()) {
        ASSERT_EQ(reserved.value(ix, iy), DistanceGrid::kFar);
        continue;
      }
      ASSERT_EQ(reserved.value(ix, iy), grown.value(gx, gy)) << ix << " " << iy;
      ++compared;
    }
  EXPECT_GT(compared, 10000);
}

TEST(DistanceGrid, ClearEmptiesIt) {
  DistanceGrid g(0.05, 0.3, 4, 2);
  g.insert({{{0.0, 0.0}, {1.0, 0.0}}}, Pose2());
  EXPECT_FALSE(g.empty());
  g.clear();
  EXPECT_TRUE(g.empty());
  EXPECT_EQ(g.value(0, 0), DistanceGrid::kFar);
  EXPECT_EQ(g.nearest_segment(0, 0), -1);
}

// A copy (the studio's pipeline checkpoints copy the submap) holds the same cells and segments
// and is independent of the original.
TEST(DistanceGrid, ClearedAndGrownAgainOnItsOldBuffersItHoldsWhatAFreshGridHolds) {
  // Growth and clear() keep the buffers they let go for the next growth (with the ids of the
  // scans before in them): the cells must be those of a grid that never held anything.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  const auto line_at = [&](double x, double y) {
    SurfacePolyline line;
    for (int i = 0; i < 6; ++i) line.emplace_back(x + u(rng), y + u(rng));
    return std::vector<SurfacePolyline>{line};
  };
  DistanceGrid used(0.05, 0.3, 4, 2);
  for (int k = 0; k < 4; ++k) used.insert(line_at(12.0 * k, 5.0 * k), Pose2());  // grows 3 times
  used.clear();
  std::vector<std::vector<SurfacePolyline>> later;
  for (int k = 0; k < 5; ++k) later.push_back(line_at(-3.0 - 9.0 * k, 2.0 * k));
  DistanceGrid fresh(0.05, 0.3, 4, 2);
  for (const auto& outline : later) {
    used.insert(outline, Pose2(0.2, -0.1, 0.3));
    fresh.insert(outline, Pose2(0.2, -0.1, 0.3));
  }
  ASSERT_EQ(used.width(), fresh.width());
  ASSERT_EQ(used.height(), fresh.height());
  ASSERT_EQ(used.origin_m(), fresh.origin_m());
  ASSERT_EQ(used.segments().size(), fresh.segments().size());
  int near = 0;
  for (int iy = -2; iy < fresh.height() + 2; ++iy)
    for (int ix = -2; ix < fresh.width() + 2; ++ix) {
      ASSERT_EQ(used.value(ix, iy), fresh.value(ix, iy)) << ix << " " << iy;
      ASSERT_EQ(used.nearest_segment(ix, iy), fresh.nearest_segment(ix, iy)) << ix << " " << iy;
      near += fresh.value(ix, iy) != DistanceGrid::kFar;
    }
  EXPECT_GT(near, 1000);
  for (int l = 1; l < fresh.levels(); ++l) {
    const int f = fresh.level_factor(l);
    for (int cy = -1; cy <= fresh.height() / f; ++cy)
      for (int cx = -1; cx <= fresh.width() / f; ++cx)
        ASSERT_EQ(used.level_value(l, cx, cy), fresh.level_value(l, cx, cy));
  }
}

TEST(DistanceGrid, ACopyHoldsTheSameCellsAndIsIndependent) {
  DistanceGrid g(0.05, 0.3, 4, 2);
  g.insert({{{1.0, 1.0}, {3.0, 1.5}, {3.2, 3.0}}}, Pose2(0.3, -0.2, 0.4));
  DistanceGrid copy(g);
  ASSERT_EQ(copy.width(), g.width());
  ASSERT_EQ(copy.height(), g.height());
  ASSERT_EQ(copy.segments().size(), g.segments().size());
  int near = 0;
  for (int iy = 0; iy < g.height(); ++iy)
    for (int ix = 0; ix < g.width(); ++ix) {
      ASSERT_EQ(copy.value(ix, iy), g.value(ix, iy));
      ASSERT_EQ(copy.nearest_segment(ix, iy), g.nearest_segment(ix, iy));
      near += g.value(ix, iy) != DistanceGrid::kFar;
    }
  EXPECT_GT(near, 500);
  g.clear();
  EXPECT_TRUE(g.empty());
  EXPECT_FALSE(copy.empty());
  DistanceGrid assigned(0.1, 0.5, 2, 1);
  assigned = copy;
  EXPECT_EQ(assigned.segments().size(), copy.segments().size());
  EXPECT_EQ(assigned.resolution_m(), 0.05);
}

}  // namespace
}  // namespace parkmap
