// The multi-storey preset is what issue 18 asks of "a bigger loop": a floor of at least
// 120 m x 60 m inside outer walls, >= 250 bays in regular rows (some empty), blind corners at
// the aisle ends, and a drive that returns to its start at least twice in one lap.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/sim/drive.h"
#include "core/sim/presets.h"
#include "core/sim/scene.h"
#include "tests/core/sim/preset_geometry.h"

namespace parkmap {
namespace {

using test::segments_touch;

// Whether the sight line a -> b crosses any wall of the layout.
bool blocked_by_wall(const Layout& l, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  for (const auto& w : l.walls) {
    for (size_t i = 0; i + 1 < w.points.size(); ++i) {
      if (segments_touch(a, b, w.points[i], w.points[i + 1])) return true;
    }
  }
  return false;
}

TEST(PresetsMultiStorey, FloorOfAtLeast120By60MetresWith250BaysInRegularRows) {
  const Layout l = preset_layout("multi-storey");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& w : l.walls) {
    for (const auto& p : w.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  EXPECT_GE(hi.x() - lo.x(), 120.0);
  EXPECT_GE(hi.y() - lo.y(), 60.0);
  // The drive stays inside the outer walls.
  const Drive drive(l.path);
  for (double d = 0.0; d < drive.length_m(); d += 1.0) {
    const Eigen::Vector2d p = drive.pose_at_distance(d).translation();
    EXPECT_GT(p.x(), lo.x());
    EXPECT_LT(p.x(), hi.x());
    EXPECT_GT(p.y(), lo.y());
    EXPECT_LT(p.y(), hi.y());
  }

  int bays = 0;
  for (const auto& r : l.rows) {
    EXPECT_EQ(r.style, BayStyle::kPerpendicular);
    EXPECT_DOUBLE_EQ(r.pitch_m, 2.5);
    EXPECT_NEAR(r.heading_rad, 0.0, 1e-12);
    bays += r.bays;
  }
  EXPECT_GE(bays, 250);
  EXPECT_EQ(l.rows.size(), 6u);
  EXPECT_GE(l.pillars.size(), 20u);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene s = build_scene(l, seed);
    EXPECT_GE(s.cars.size(), 0.7 * bays) << "seed " << seed;
    EXPECT_LE(s.cars.size(), 0.9 * bays) << "seed " << seed << ": some bays empty";
    double shortest = 1e9, longest = 0.0;
    for (const auto& c : s.cars) {
      shortest = std::min(shortest, c.box.length_m);
      longest = std::max(longest, c.box.length_m);
    }
    EXPECT_LT(shortest, 4.0) << "seed " << seed << ": a mix of car lengths";
    EXPECT_GT(longest, 4.8) << "seed " << seed;
  }
}

// On the end drives (x = -7 and x = 120), 8 m before the mouth of an aisle the drive turns
// into or passes (aisle 2 from both sides, aisle 3 from the south), a stair core hides the
// aisle: the sight line to a point 20 m into it crosses a wall; at the mouth it is open.
TEST(PresetsMultiStorey, CoresHideTheNextAisleFromTheEndDrives) {
  const Layout l = preset_layout("multi-storey");
  const std::pair<double, double> approaches[] = {{30.0, -8.0}, {30.0, 8.0}, {50.0, -8.0}};
  for (const auto& [aisle_y, dy] : approaches) {
    EXPECT_TRUE(blocked_by_wall(l, {-7.0, aisle_y + dy}, {20.0, aisle_y})) << aisle_y << " " << dy;
    EXPECT_TRUE(blocked_by_wall(l, {120.0, aisle_y + dy}, {92.5, aisle_y})) << aisle_y << " " << dy;
    EXPECT_FALSE(blocked_by_wall(l, {-7.0, aisle_y}, {20.0, aisle_y})) << aisle_y;
    EXPECT_FALSE(blocked_by_wall(l, {120.0, aisle_y}, {92.5, aisle_y})) << aisle_y;
  }
}

// One lap leaves the start and comes back within 1 m of it twice (once half-way, once at the
// lap's end), heading the same way both times.
TEST(PresetsMultiStorey, TheDriveReturnsToItsStartTwicePerLap) {
  const Layout l = preset_layout("multi-storey");
  const Drive drive(l.path);
  EXPECT_TRUE(drive.loop());
  EXPECT_GE(drive.length_m(), 500.0);
  EXPECT_LE(drive.length_m(), 700.0);
  const Pose2 start = drive.pose_at_distance(0.0);
  // A return: the samples after having been > 30 m away that come within 1 m of the start;
  // its closest one lies on the start and heads the start's way.
  int returns = 0;
  bool away = false;
  double furthest = 0.0, closest = 1e9, heading_off = 0.0;
  auto finish_return = [&] {
    if (closest > 1.0) return;
    ++returns;
    EXPECT_LT(closest, 0.05) << "return " << returns;
    EXPECT_LT(heading_off, 0.01) << "return " << returns;
    closest = 1e9;
  };
  for (double d = 0.0; d <= drive.length_m(); d += 0.05) {
    const Pose2 p = drive.pose_at_distance(d);
    const double gap = (p.translation() - start.translation()).norm();
    furthest = std::max(furthest, gap);
    if (gap > 30.0) away = true;
    if (away && gap < 1.0 && gap < closest) {
      closest = gap;
      heading_off = std::abs(angle_diff(p.theta, start.theta));
    }
    if (away && gap >= 1.0 && closest <= 1.0) {
      finish_return();
      away = gap > 30.0;
    }
  }
  // The lap's last samples: the start again (pose_at_distance wraps the loop).
  const Pose2 end = drive.pose_at_distance(drive.length_m() - 1e-6);
  const double end_gap = (end.translation() - start.translation()).norm();
  if (end_gap < closest) {
    closest = end_gap;
    heading_off = std::abs(angle_diff(end.theta, start.theta));
  }
  finish_return();
  EXPECT_EQ(returns, 2);
  EXPECT_GT(furthest, 100.0);
}

}  // namespace
}  // namespace parkmap
