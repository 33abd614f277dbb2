#include "core/io/scan_points_export.h"

#include <gtest/gtest.h>

namespace parkmap {
namespace {

// Replays a fixed list of records.
class ListSource : public ScanSource {
 public:
  explicit ListSource(std::vector<ScanRecord> records) : records_(std::move(records)) {}
  std::optional<ScanRecord> next() override {
    if (next_ >= records_.size()) return std::nullopt;
    return records_[next_++];
  }
  const ReadStats& stats() const override { return stats_; }
  std::string name() const override { return "list"; }

 private:
  std::vector<ScanRecord> records_;
  size_t next_ = 0;
  ReadStats stats_;
};

// Three beams at -90, 0 and +90 deg.
ScanRecord three_beam_scan(double t_s, float r0, float r1, float r2) {
  ScanRecord rec;
  rec.scan.t_s = t_s;
  rec.scan.angle_min_rad = -kPi / 2;
  rec.scan.angle_increment_rad = kPi / 2;
  rec.scan.ranges_m = {r0, r1, r2};
  rec.scan.mark_valid_by_range();
  return rec;
}

TEST(PoseAt, InterpolatesPositionAndHeadingAlongTheShorterArc) {
  const Trajectory t = {{0.0, Pose2(0, 0, 3.0)}, {1.0, Pose2(2, 4, -3.0)}};
  const auto p = pose_at(t, 0.25);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->x, 0.5, 1e-12);
  EXPECT_NEAR(p->y, 1.0, 1e-12);
  // From 3.0 to -3.0 through pi (0.283 rad), not through 0 (6 rad).
  EXPECT_NEAR(angle_diff(p->theta, 3.0 + 0.25 * (2 * kPi - 6.0)), 0.0, 1e-12);
  EXPECT_FALSE(pose_at(t, -0.6));
  EXPECT_FALSE(pose_at(t, 1.6));
  EXPECT_NEAR(pose_at(t, 1.4)->x, 2.0, 1e-12);  // clamped within the tolerance
  EXPECT_FALSE(pose_at({}, 0.0));
}

TEST(WorldScanPoints, BeamEndpointsGoThroughRobotAndSensorPoses) {
  std::vector<ScanRecord> recs = {three_beam_scan(0.0, 1.0f, 2.0f, 100.0f),
                                  three_beam_scan(1.0, 1.0f, 2.0f, 3.0f),
                                  three_beam_scan(9.0, 1.0f, 1.0f, 1.0f)};
  for (auto& r : recs) r.scan.sensor_in_robot = Pose2(0.5, 0.0, 0.0);
  ListSource source(recs);
  // Robot at the origin facing +x, then at (10, 0) facing +y.
  const Trajectory t = {{0.0, Pose2(0, 0, 0)}, {1.0, Pose2(10, 0, kPi / 2)}};
  const WorldScanPoints w = world_scan_points(source, t);
  EXPECT_EQ(w.scans_used, 2);
  EXPECT_EQ(w.scans_outside, 1);  // t = 9 s is far beyond the trajectory
  // Scan 1 (sensor at (0.5, 0)): right beam (0.5, -1), forward (2.5, 0); 100 m is no return.
  // Scan 2 (sensor at (10, 0.5) facing +y): right (11, 0.5), forward (10, 2.5), left (7, 0.5).
  const std::vector<Eigen::Vector2d> expected = {
      {0.5, -1.0}, {2.5, 0.0}, {11.0, 0.5}, {10.0, 2.5}, {7.0, 0.5}};
  ASSERT_EQ(w.points.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR((w.points[i] - expected[i]).norm(), 0.0, 1e-9) << i;
  }
}

TEST(WorldScanPoints, RepeatedHitsOfOneSpotAreThinned) {
  std::vector<ScanRecord> recs;
  for (int k = 0; k < 50; ++k) recs.push_back(three_beam_scan(0.01 * k, 5.0f, 5.0f, 5.0f));
  ListSource source(recs);
  const WorldScanPoints w = world_scan_points(source, {{0.0, Pose2()}, {1.0, Pose2()}});
  EXPECT_EQ(w.scans_used, 50);
  EXPECT_EQ(w.points.size(), 3u);
}

TEST(WorldScanPoints, ReportsProgressAndTheFirstScanOutsideTheTrajectory) {
  std::vector<ScanRecord> recs;
  for (int k = 0; k < 6; ++k) recs.push_back(three_beam_scan(1.0 * k, 5.0f, 5.0f, 5.0f));
  ListSource source(recs);
  std::vector<int64_t> calls;
  // Poses over [0, 2] s: with the 0.5 s tolerance, scans 3, 4 and 5 (t = 3, 4, 5 s) have none.
  const WorldScanPoints w = world_scan_points(source, {{0.0, Pose2()}, {2.0, Pose2()}}, 0.05,
                                              [&](int64_t read) { calls.push_back(read); });
  EXPECT_EQ(calls, (std::vector<int64_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(w.scans_used, 3);
  EXPECT_EQ(w.scans_outside, 3);
  EXPECT_EQ(w.first_outside_index, 3);
  EXPECT_DOUBLE_EQ(w.first_outside_t_s, 3.0);
  ListSource inside({three_beam_scan(0.0, 5.0f, 5.0f, 5.0f)});
  EXPECT_EQ(world_scan_points(inside, {{0.0, Pose2()}}).first_outside_index, -1);
}

}  // namespace
}  // namespace parkmap
