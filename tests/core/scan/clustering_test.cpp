#include "core/scan/clustering.h"

#include <gtest/gtest.h>

#include "tests/core/scan/synthetic_scan_helpers.h"

namespace parkmap {
namespace {

TEST(Clustering, SeparatesObjectsByTheRangeAdaptiveGap) {
  test::SyntheticWorld w;
  w.add_wall({5, -1}, {5, 1});  // bearings about -11..11 deg
  w.add_wall({6, 2}, {6, 4});   // behind and to the left: a 1 m gap in range
  const LaserScan scan = test::ray_cast(w);
  SegmentationOptions opt;
  const BeamClusters c = cluster_beams(scan, opt);
  ASSERT_EQ(c.clusters.size(), 2u);
  for (const auto& cl : c.clusters) {
    EXPECT_TRUE(scan.is_valid(cl.first_beam));
    EXPECT_TRUE(scan.is_valid(cl.last_beam));
  }
  // Every valid beam is labelled with the cluster containing it; invalid ones are -1.
  for (int i = 0; i < scan.size(); ++i) {
    const int k = c.beam_cluster[static_cast<size_t>(i)];
    if (!scan.is_valid(i)) {
      EXPECT_EQ(k, -1);
      continue;
    }
    ASSERT_GE(k, 0);
    EXPECT_LE(c.clusters[static_cast<size_t>(k)].first_beam, i);
    EXPECT_GE(c.clusters[static_cast<size_t>(k)].last_beam, i);
  }
}

TEST(Clustering, GapGrowsWithRange) {
  // Two points 0.5 m apart at 10 m: one cluster when the per-metre term allows 0.15 + 0.05*10.
  LaserScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = 0.05;  // 0.5 m between neighbours at 10 m
  scan.ranges_m = {10.0f, 10.0f, 10.0f};
  scan.mark_valid_by_range();
  SegmentationOptions opt;
  opt.cluster_gap_base_m = 0.15;
  opt.cluster_gap_per_m = 0.0;
  EXPECT_EQ(cluster_beams(scan, opt).clusters.size(), 3u);
  opt.cluster_gap_per_m = 0.05;
  EXPECT_EQ(cluster_beams(scan, opt).clusters.size(), 1u);
}

TEST(Clustering, InvalidBeamsNeitherJoinNorBreak) {
  LaserScan scan;
  scan.angle_min_rad = 0.0;
  scan.angle_increment_rad = 0.01;
  scan.ranges_m = {5.0f, 5.0f, 0.0f, 5.0f, 30.0f, 5.0f};
  scan.mark_valid_by_range();
  const BeamClusters c = cluster_beams(scan, SegmentationOptions{});
  ASSERT_EQ(c.clusters.size(), 1u);
  EXPECT_EQ(c.clusters[0].first_beam, 0);
  EXPECT_EQ(c.clusters[0].last_beam, 5);
  EXPECT_EQ(c.beam_cluster, (std::vector<int>{0, 0, -1, 0, -1, 0}));
}

}  // namespace
}  // namespace parkmap
