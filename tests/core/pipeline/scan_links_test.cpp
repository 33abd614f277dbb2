// The scan linker (core/pipeline/scan_links.h): links between steps measure the true motion,
// and a copy (the studio's checkpoints) goes on exactly as the original would, whichever links
// first, though the two share their submap until then.
#include "core/pipeline/scan_links.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/core/scanmatch/scan_world_helpers.h"

namespace parkmap {
namespace {

std::vector<Pose2> path() {
  std::vector<Pose2> out;
  for (int i = 0; i < 12; ++i) out.emplace_back(-4.0 + 0.5 * i, -1.0 + 0.1 * i, 0.05 * i);
  return out;
}

TEST(ScanLinker, LinksMeasureTheTrueMotionAndACopyGoesOnAsTheOriginal) {
  const test::World world = test::room();
  const std::vector<Pose2> truth = path();
  ScanLinker original{ScanMatchOptions{}};
  std::optional<ScanLinker> copy;
  std::vector<std::optional<MotionEstimate>> a, b;
  for (size_t i = 0; i < truth.size(); ++i) {
    const LaserScan scan = test::cast(world, truth[i]);
    // The odometry: the truth, 5 cm and 1 deg off per step.
    const Pose2 odometry = truth[i] * Pose2(0.05 * i, 0.0, 0.017 * i);
    if (i == 6) copy.emplace(original);
    if (copy) {
      // The copy links first; the original, still sharing the submap, must not see it.
      b.push_back(copy->link(scan, odometry, odometry));
      copy->kept();
    }
    a.push_back(original.link(scan, odometry, odometry));
    original.kept();
    if (i > 0) {
      ASSERT_TRUE(a.back().has_value()) << i;
      const Pose2 t = truth[i - 1].between(truth[i]);
      EXPECT_NEAR(a.back()->delta.x, t.x, 0.02) << i;
      EXPECT_NEAR(a.back()->delta.y, t.y, 0.02) << i;
      EXPECT_NEAR(a.back()->delta.theta, t.theta, 0.005) << i;
    }
  }
  ASSERT_EQ(b.size(), 6u);
  for (size_t k = 0; k < b.size(); ++k) {
    ASSERT_TRUE(b[k].has_value());
    const MotionEstimate& x = *a[6 + k];
    EXPECT_EQ(b[k]->delta.x, x.delta.x) << k;
    EXPECT_EQ(b[k]->delta.y, x.delta.y) << k;
    EXPECT_EQ(b[k]->delta.theta, x.delta.theta) << k;
  }
  EXPECT_EQ(std::count_if(a.begin(), a.end(), [](const auto& l) { return l.has_value(); }), 11);
}

}  // namespace
}  // namespace parkmap
