// The map-level audit (core/mapping/map_audit.h): a vehicle blocks every ray, from anywhere; a
// box that rays cross, or that returns lie in, is structure.
#include "core/mapping/map_audit.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap {
namespace {

// A scan from `robot` (world) whose matched returns are `world_points` (world frame), with the
// sensor 0.3 m ahead of the robot's centre.
// Taken at t_s (the vehicle below is seen from 100 to 110 s).
AuditScan scan_at(const Pose2& robot, const std::vector<Eigen::Vector2d>& world_points,
                  double t_s = 105.0) {
  auto points = std::make_shared<ScanPoints>();
  for (const auto& w : world_points) points->matched.push_back(robot.inverse_transform(w));
  return {points, Eigen::Vector2d(0.3, 0.0), robot, t_s};
}

// Returns on a wall at y = 5, x from -5 to 5 every 0.25 m.
std::vector<Eigen::Vector2d> wall() {
  std::vector<Eigen::Vector2d> out;
  for (double x = -5.0; x <= 5.0; x += 0.25) out.emplace_back(x, 5.0);
  return out;
}

// Between the robot and the wall, seen from 100 to 110 s.
const AuditedVehicle kBox{{Pose2(0.0, 2.5, 0.0), 4.5, 1.8}, 100.0, 110.0};

TEST(MapAudit, RaysThatCrossTheCoreDropTheBox) {
  const StructureOptions o;
  // From below the box, the rays to the wall pass straight through it: nothing is there.
  const auto audit = audit_vehicles({kBox}, {scan_at(Pose2(-0.3, 0.0, 0.0), wall())}, o);
  ASSERT_EQ(audit.size(), 1u);
  // The core is 2.7 m long (4.5 x 0.6): the rays to x within about +-1.35 m x (5 / 3.05) cross it.
  EXPECT_GT(audit[0].rays_through, o.map_max_rays_through);
  EXPECT_EQ(audit[0].points_inside, 0);
  EXPECT_FALSE(audit[0].keep);
}

TEST(MapAudit, AVehicleThatBlocksTheRaysIsKept) {
  const StructureOptions o;
  // The returns lie on the box's near long side (y = 1.6) and beyond the box to either side:
  // no ray enters the core.
  std::vector<Eigen::Vector2d> pts;
  for (double x = -2.2; x <= 2.2; x += 0.2) pts.emplace_back(x, 1.6);
  for (const auto& w : wall())
    if (std::abs(w.x()) > 4.0) pts.push_back(w);
  const auto audit = audit_vehicles({kBox}, {scan_at(Pose2(-0.3, 0.0, 0.0), pts)}, o);
  EXPECT_EQ(audit[0].rays_through, 0);
  EXPECT_EQ(audit[0].points_inside, 0);
  EXPECT_TRUE(audit[0].keep);
}

TEST(MapAudit, ReturnsInTheCoreAreCountedApart) {
  StructureOptions o;
  std::vector<Eigen::Vector2d> pts;
  for (double x = -1.0; x <= 1.0; x += 0.2) pts.emplace_back(x, 2.5);  // 11 inside the core
  const auto audit = audit_vehicles({kBox}, {scan_at(Pose2(-0.3, 0.0, 0.0), pts)}, o);
  EXPECT_EQ(audit[0].points_inside, 11);
  EXPECT_EQ(audit[0].rays_through, 0);
  EXPECT_FALSE(audit[0].keep);
  o.map_max_points_inside = -1;  // that test off: the box stays
  o.map_min_free_flanks = 0;     // (rays cross only the flank before it: walled in)
  EXPECT_TRUE(audit_vehicles({kBox}, {scan_at(Pose2(-0.3, 0.0, 0.0), pts)}, o)[0].keep);
}

TEST(MapAudit, RaysBeyondTheRangeAndOffChecksCountNothing) {
  StructureOptions o;
  o.map_audit_range_m = 4.0;  // the wall is 5 m away: its rays are not used
  auto audit = audit_vehicles({kBox}, {scan_at(Pose2(-0.3, 0.0, 0.0), wall())}, o);
  EXPECT_EQ(audit[0].rays_through, 0);
  EXPECT_TRUE(audit[0].keep);
  o = StructureOptions{};
  o.map_max_rays_through = o.map_max_points_inside = -1;
  o.map_min_free_flanks = 0;
  audit = audit_vehicles({kBox}, {scan_at(Pose2(-0.3, 0.0, 0.0), wall())}, o);
  EXPECT_EQ(audit[0].rays_through, 0);
  EXPECT_TRUE(audit[0].keep);
}

TEST(MapAudit, WithAWindowOnlyScansNearTheTimeTheVehicleWasSeenCount) {
  StructureOptions o;
  o.map_audit_window_s = 120.0;
  // Ten minutes later the place is empty (the car left): no structure for that.
  const AuditScan later = scan_at(Pose2(-0.3, 0.0, 0.0), wall(), 110.0 + 600.0);
  EXPECT_EQ(audit_vehicles({kBox}, {later}, o)[0].rays_through, 0);
  // Within the window it counts, as from any time with the window off.
  const AuditScan soon = scan_at(Pose2(-0.3, 0.0, 0.0), wall(), 110.0 + o.map_audit_window_s);
  EXPECT_FALSE(audit_vehicles({kBox}, {soon}, o)[0].keep);
  o.map_audit_window_s = -1.0;
  EXPECT_FALSE(audit_vehicles({kBox}, {later}, o)[0].keep);
}

// A segment of the simulated world (world frame).
struct Wall {
  Eigen::Vector2d a, b;
};

// The four sides of a box.
std::vector<Wall> sides_of(const OrientedBox& box) {
  const auto c = box.corners();
  return {{c[0], c[1]}, {c[1], c[2]}, {c[2], c[3]}, {c[3], c[0]}};
}

// Scans along the aisle y = -2, x from -8 to 8 every 0.5 m (robot facing +x, sensor 0.3 m
// ahead), each a 360-degree sweep every 0.5 degrees against `world` out to 20 m.
std::vector<AuditScan> drive_past(const std::vector<Wall>& world) {
  std::vector<AuditScan> scans;
  for (double x = -8.0; x <= 8.0; x += 0.5) {
    const Pose2 robot(x - 0.3, -2.0, 0.0);
    const Eigen::Vector2d o(x, -2.0);
    std::vector<Eigen::Vector2d> hits;
    for (int k = 0; k < 720; ++k) {
      const double a = k * M_PI / 360.0;
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      double best = 20.0;
      for (const Wall& w : world) {
        const Eigen::Vector2d e = w.b - w.a;
        const double den = d.x() * e.y() - d.y() * e.x();
        if (std::abs(den) < 1e-12) continue;
        const Eigen::Vector2d q = w.a - o;
        const double t = (q.x() * e.y() - q.y() * e.x()) / den;
        const double u = (q.x() * d.y() - q.y() * d.x()) / den;
        if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
      }
      if (best < 20.0) hits.push_back(o + best * d);
    }
    scans.push_back(scan_at(robot, hits));
  }
  return scans;
}

// Three cars nose to the aisle at a 2.5 m pitch (0.7 m between them), a wall 0.35 m behind.
const OrientedBox kMiddleCar{Pose2(0.0, 3.0, M_PI / 2), 4.5, 1.8};

TEST(MapAudit, ACarInARowHasFreeFlanksBesideIt) {
  std::vector<Wall> world{{{-10.0, 5.6}, {10.0, 5.6}}};
  for (double x : {-2.5, 0.0, 2.5})
    for (const Wall& w : sides_of({Pose2(x, 3.0, M_PI / 2), 4.5, 1.8})) world.push_back(w);
  const StructureOptions o;
  const auto audit = audit_vehicles({{kMiddleCar, 100.0, 110.0}}, drive_past(world), o);
  EXPECT_EQ(audit[0].rays_through, 0);
  // The aisle before it and the gaps either side (box frame: x along the car, +x away from
  // the aisle); behind it the wall 0.35 m away leaves no 0.25 m of free ray in the flank.
  EXPECT_GE(audit[0].flank_rays[static_cast<size_t>(Flank::kRear)], o.map_flank_min_rays);
  EXPECT_GE(audit[0].flank_rays[static_cast<size_t>(Flank::kLeft)], o.map_flank_min_rays);
  EXPECT_GE(audit[0].flank_rays[static_cast<size_t>(Flank::kRight)], o.map_flank_min_rays);
  EXPECT_EQ(audit[0].flank_rays[static_cast<size_t>(Flank::kFront)], 0);
  EXPECT_EQ(audit[0].free_flanks, 3);
  EXPECT_TRUE(audit[0].keep);
}

TEST(MapAudit, ABoxBehindAWallIsWalledInAndDropped) {
  // A wall along the aisle where the cars' noses were: a box fitted to its face lies behind it.
  const std::vector<Wall> world{{{-10.0, 0.75}, {10.0, 0.75}}};
  StructureOptions o;
  const auto audit = audit_vehicles({{kMiddleCar, 100.0, 110.0}}, drive_past(world), o);
  EXPECT_EQ(audit[0].rays_through, 0);
  EXPECT_EQ(audit[0].points_inside, 0);
  EXPECT_GT(audit[0].flank_rays[static_cast<size_t>(Flank::kRear)], 100);
  EXPECT_EQ(audit[0].free_flanks, 1);
  EXPECT_FALSE(audit[0].keep);
  o.map_min_free_flanks = 0;  // the test off
  EXPECT_TRUE(audit_vehicles({{kMiddleCar, 100.0, 110.0}}, drive_past(world), o)[0].keep);
}

TEST(MapAudit, AFewRaysThroughAWindowDoNotFreeAFlank) {
  // A 0.1 m window in the wall beside the box, a building's far wall at y = 8: rays pass the
  // window into the flank, a few percent of those that cross the flank before the wall.
  const std::vector<Wall> world{
      {{-10.0, 0.75}, {1.3, 0.75}}, {{1.4, 0.75}, {10.0, 0.75}}, {{-10.0, 8.0}, {10.0, 8.0}}};
  StructureOptions o;
  const auto scans = drive_past(world);
  const auto audit = audit_vehicles({{kMiddleCar, 100.0, 110.0}}, scans, o);
  const int window = audit[0].flank_rays[static_cast<size_t>(Flank::kRight)];
  const int aisle = audit[0].flank_rays[static_cast<size_t>(Flank::kRear)];
  EXPECT_GE(window, o.map_flank_min_rays);
  EXPECT_LT(window, o.map_flank_min_fraction * aisle);
  EXPECT_FALSE(audit[0].keep);
  EXPECT_EQ(audit[0].free_flanks, 1);
  o.map_flank_min_fraction = 0.0;  // any rays free it
  EXPECT_GE(audit_vehicles({{kMiddleCar, 100.0, 110.0}}, scans, o)[0].free_flanks, 2);
}

TEST(MapAudit, TheFlanksLieOutsideTheBoxBeyondTheGap) {
  const StructureOptions o;
  const OrientedBox box{Pose2(1.0, 2.0, M_PI / 2), 4.5, 1.8};
  const OrientedBox front = audit_flank(box, Flank::kFront, o);
  // Beyond the +x end (world +y here), gap then depth, as wide as the box less the gap.
  EXPECT_NEAR(front.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(front.pose.y, 2.0 + 2.25 + o.map_flank_gap_m + 0.5 * o.map_flank_depth_m, 1e-12);
  EXPECT_DOUBLE_EQ(front.length_m, o.map_flank_depth_m);
  EXPECT_DOUBLE_EQ(front.width_m, 1.8 - 2.0 * o.map_flank_gap_m);
  const OrientedBox right = audit_flank(box, Flank::kRight, o);
  EXPECT_NEAR(right.pose.x, 1.0 + 0.9 + o.map_flank_gap_m + 0.5 * o.map_flank_depth_m, 1e-12);
  EXPECT_NEAR(right.pose.y, 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(right.length_m, 4.5 - 2.0 * o.map_flank_gap_m);
}

TEST(MapAudit, TheCoreIsTheBoxScaledAboutItsCentre) {
  const StructureOptions o;
  const OrientedBox c = audit_core(OrientedBox{Pose2(1.0, 2.0, 0.5), 5.0, 2.0}, o);
  EXPECT_DOUBLE_EQ(c.length_m, 5.0 * o.map_core_length_ratio);
  EXPECT_DOUBLE_EQ(c.width_m, 2.0 * o.map_core_width_ratio);
  EXPECT_DOUBLE_EQ(c.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(c.pose.theta, 0.5);
}

}  // namespace
}  // namespace parkmap
