#include "core/detection/tree_extractor.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

// A 361-beam, 0.5 degree scan (Victoria Park's SICK) of circles and segments, ray-cast exactly;
// beams hitting nothing have no return.
struct Circle {
  Eigen::Vector2d c;
  double r;
};
struct Wall {
  Eigen::Vector2d a, b;
};

LaserScan cast(const std::vector<Circle>& circles, const std::vector<Wall>& walls = {}) {
  LaserScan s;
  s.angle_min_rad = -kPi / 2.0;
  s.angle_increment_rad = kPi / 360.0;
  s.max_range_m = 80.0;
  for (int i = 0; i < 361; ++i) {
    const double a = s.angle(i);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    double best = 81.91;  // Victoria Park's "no reflection"
    for (const Circle& c : circles) {
      const double b = d.dot(c.c);
      const double disc = b * b - (c.c.squaredNorm() - c.r * c.r);
      if (disc >= 0.0 && b - std::sqrt(disc) > 0.0) best = std::min(best, b - std::sqrt(disc));
    }
    for (const Wall& w : walls) {
      const Eigen::Vector2d e = w.b - w.a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (w.a.x() * e.y() - w.a.y() * e.x()) / den;
      const double u = (w.a.x() * d.y() - w.a.y() * d.x()) / den;
      if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
    }
    s.ranges_m.push_back(static_cast<float>(best));
  }
  s.mark_valid_by_range();
  return s;
}

TEST(TreeExtractorTest, FitsATrunkInFrontOfOpenSpace) {
  const TreeOptions o;
  const auto trunks = extract_tree_trunks(cast({{{10.0, 2.0}, 0.25}}), o);
  ASSERT_EQ(trunks.size(), 1u);
  EXPECT_NEAR(trunks[0].centre.x(), 10.0, 0.03);
  EXPECT_NEAR(trunks[0].centre.y(), 2.0, 0.03);
  EXPECT_NEAR(trunks[0].diameter_m, 0.5, 0.05);
  EXPECT_NEAR(trunks[0].range_m, std::hypot(10.0, 2.0), 0.03);
  EXPECT_LT(trunks[0].fit_rms_m, 0.01);
}

TEST(TreeExtractorTest, FindsEveryTrunkOfAFewAtDifferentRanges) {
  const TreeOptions o;
  const std::vector<Circle> trees = {{{5.0, -3.0}, 0.15}, {{15.0, 0.0}, 0.4}, {{8.0, 6.0}, 0.3}};
  const auto trunks = extract_tree_trunks(cast(trees), o);
  ASSERT_EQ(trunks.size(), trees.size());
  for (const Circle& t : trees) {
    bool found = false;
    for (const TreeTrunk& k : trunks) {
      if ((k.centre - t.c).norm() < 0.1) {
        found = true;
        // Few beams at range: the diameter is known to about one beam spacing.
        EXPECT_NEAR(k.diameter_m, 2.0 * t.r, std::abs(t.c.norm() * kPi / 360.0) + 0.02);
      }
    }
    EXPECT_TRUE(found) << t.c.transpose();
  }
}

TEST(TreeExtractorTest, CentreLiesBehindTheVisibleArc) {
  // Two beams only (a thin trunk far away): the fit must put the centre beyond the returns.
  const LaserScan s = cast({{{25.0, 0.3}, 0.2}});
  const auto trunks = extract_tree_trunks(s, TreeOptions{});
  ASSERT_EQ(trunks.size(), 1u);
  double nearest = 1e9;
  for (int i = trunks[0].first_beam; i <= trunks[0].last_beam; ++i) {
    nearest = std::min(nearest, static_cast<double>(s.ranges_m[static_cast<size_t>(i)]));
  }
  EXPECT_GT(trunks[0].range_m, nearest);
  ASSERT_LE(trunks[0].last_beam - trunks[0].first_beam, 2);
  EXPECT_NEAR(trunks[0].centre.x(), 25.0, 0.1);
  EXPECT_NEAR(trunks[0].centre.y(), 0.3, 0.1);
}

TEST(TreeExtractorTest, RejectsWallsPlanksAndTrunksAgainstAWall) {
  const TreeOptions o;
  // A long wall: too many beams.
  EXPECT_TRUE(extract_tree_trunks(cast({}, {{{6.0, -10.0}, {6.0, 10.0}}}), o).empty());
  // A flat plank 0.6 m wide, standing free: the circle does not fit.
  EXPECT_TRUE(extract_tree_trunks(cast({}, {{{6.0, -0.3}, {6.0, 0.3}}}), o).empty());
  // A trunk 0.3 m in front of a wall: no range step beside it, it is part of the surface.
  EXPECT_TRUE(
      extract_tree_trunks(cast({{{10.0, 0.0}, 0.2}}, {{{10.5, -20.0}, {10.5, 20.0}}}), o).empty());
  // The same trunk with the wall 3 m behind stands out.
  EXPECT_EQ(
      extract_tree_trunks(cast({{{10.0, 0.0}, 0.2}}, {{{13.2, -20.0}, {13.2, 20.0}}}), o).size(),
      1u);
}

TEST(TreeExtractorTest, RejectsTrunksOutsideTheBounds) {
  TreeOptions o;
  // Beyond max_range_m.
  EXPECT_TRUE(extract_tree_trunks(cast({{{40.0, 0.0}, 0.4}}), o).empty());
  // Wider than max_diameter_m.
  EXPECT_TRUE(extract_tree_trunks(cast({{{8.0, 0.0}, 1.0}}), o).empty());
  // Cut by the field of view (right at the first beam, bearing -90 degrees).
  EXPECT_TRUE(extract_tree_trunks(cast({{{0.0, -6.0}, 0.3}}), o).empty());
  o.max_range_m = 50.0;
  EXPECT_EQ(extract_tree_trunks(cast({{{40.0, 0.0}, 0.4}}), o).size(), 1u);
}

TEST(TreeExtractorTest, NoiseGrowsWithRangeAndIsLongestAlongTheBeam) {
  const TreeOptions o;
  const auto near = extract_tree_trunks(cast({{{3.0, 4.0}, 0.3}}), o);
  const auto far = extract_tree_trunks(cast({{{12.0, 16.0}, 0.3}}), o);
  ASSERT_EQ(near.size(), 1u);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_GT(far[0].cov.determinant(), near[0].cov.determinant());
  // Along the beam (u) the range noise, across it (v) the bearing noise times the range.
  const Eigen::Vector2d u = near[0].centre.normalized(), v(-u.y(), u.x());
  const double sr = o.sigma_range_m + o.sigma_range_per_m * near[0].range_m;
  const double sb = near[0].range_m * o.sigma_bearing_rad;
  EXPECT_NEAR(u.dot(near[0].cov * u), sr * sr, 1e-9);
  EXPECT_NEAR(v.dot(near[0].cov * v), sb * sb, 1e-9);
  EXPECT_NEAR(u.dot(near[0].cov * v), 0.0, 1e-9);
}

TEST(TreeExtractorTest, ObservationsCarryCentreNoiseAndDiameter) {
  TreeExtractor x{TreeOptions{}};
  EXPECT_EQ(x.kind(), LandmarkKind::kTrees);
  EXPECT_EQ(x.shape().kind, LandmarkKind::kTrees);
  const LandmarkExtraction e = x.extract(cast({{{10.0, 2.0}, 0.25}, {{6.0, -4.0}, 0.2}}));
  ASSERT_EQ(e.trees.size(), 2u);
  ASSERT_EQ(e.observations.size(), 2u);
  EXPECT_EQ(e.detection, nullptr);
  for (size_t k = 0; k < 2; ++k) {
    const LandmarkObservation& ob = e.observations[k];
    EXPECT_EQ(ob.source, static_cast<int>(k));
    EXPECT_DOUBLE_EQ(ob.z.x(), e.trees[k].centre.x());
    EXPECT_DOUBLE_EQ(ob.z.y(), e.trees[k].centre.y());
    EXPECT_DOUBLE_EQ(ob.support, e.trees[k].diameter_m);
    const Eigen::Matrix2d noise = ob.noise.topLeftCorner<2, 2>();
    EXPECT_TRUE(noise.isApprox(e.trees[k].cov));
    EXPECT_TRUE(ob.may_create);
  }
}

}  // namespace
}  // namespace parkmap
