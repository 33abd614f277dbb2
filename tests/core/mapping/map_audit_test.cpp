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
