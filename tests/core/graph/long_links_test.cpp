// Long links (core/graph/long_links.h) on a ray-cast straight street between facades: each link
// measures the true motion over 6 m of travel; in the pose graph they hold the heading that a
// drifting dead reckoning loses; none spans a corner when turns are limited; off at 0 m.
#include "core/graph/long_links.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/graph/closure_match.h"
#include "core/mapping/map_refinement.h"
#include "tests/core/graph/drive_helpers.h"

namespace parkmap {
namespace {

// Facades 9 m either side with a recess every 7 m (doors: they fix the position along the
// street), and parked cars along both kerbs every 6 m with gaps.
test::World street() {
  test::World w;
  for (double x = -10.0; x < 130.0; x += 7.0) {
    for (const double side : {-1.0, 1.0}) {
      w.wall(x, side * 9.0, x + 5.0, side * 9.0);
      w.wall(x + 5.0, side * 9.0, x + 5.0, side * 9.6);
      w.wall(x + 5.0, side * 9.6, x + 7.0, side * 9.6);
      w.wall(x + 7.0, side * 9.6, x + 7.0, side * 9.0);
    }
  }
  for (int i = 0; i < 22; ++i) {
    if (i % 4 != 2) w.box(-5.0 + 6.0 * i, 4.5, 2.25, 0.9);
    if (i % 5 != 1) w.box(-3.0 + 6.0 * i, -4.5, 2.25, 0.9);
  }
  return w;
}

struct DriftedStreet {
  std::vector<Pose2> truth = test::drive({{0, 0}, {100, 0}}, 1.0);
  std::vector<std::shared_ptr<const ScanPoints>> points = test::scans(street(), truth, {});
  std::vector<Pose2> estimate = test::drifted(truth, 0.0008);  // 0.08 rad over the street
};

TEST(LongLinks, MeasureTheTrueMotionOverSixMetresOfAStraightStreet) {
  const DriftedStreet s;
  const LoopClosureOptions o;
  const LoopClosureSearch links = find_long_links(s.points, s.estimate, ScanMatchOptions{}, o);
  EXPECT_GE(links.accepted.size(), 60u)
      << "candidates " << links.candidates << " low score " << links.refused_for("low_score");
  for (const LoopClosure& c : links.accepted) {
    EXPECT_TRUE(c.to - c.from == 6 || c.to - c.from == 7) << c.from << " -> " << c.to;
    const Pose2 t =
        s.truth[static_cast<size_t>(c.from)].between(s.truth[static_cast<size_t>(c.to)]);
    EXPECT_NEAR(c.measured.x, t.x, 0.05) << c.from << " -> " << c.to;
    EXPECT_NEAR(c.measured.y, t.y, 0.05) << c.from << " -> " << c.to;
    EXPECT_NEAR(angle_diff(c.measured.theta, t.theta), 0.0, 0.005) << c.from << " -> " << c.to;
  }
}

TEST(LongLinks, AKeptSubmapGivesTheSameMatchAsOneBuiltAgain) {
  // Candidates in the order a search tries them, two for each older step, then one back: the
  // kept submap serves the repeats and is rebuilt for the others; each result is the one a
  // fresh submap gives, to the bit.
  const DriftedStreet s;
  const LoopClosureOptions o;
  ScanMatchOptions window;
  window.linear_search_window_m = o.long_link_window_m;
  window.angular_search_window_rad = o.long_link_window_rad;
  window.search_floor_score = o.search_floor_score;
  const std::vector<double> travel = travel_along(s.estimate);
  ClosureSubmapCache cache;
  int accepted = 0;
  for (const auto& [from, to] : std::vector<std::pair<int, int>>{
           {20, 26}, {20, 27}, {21, 27}, {21, 28}, {20, 26}, {40, 46}}) {
    const double max_travel = travel[static_cast<size_t>(to)] - 3.0;
    const ClosureMatch fresh = match_closure(s.points, s.estimate, travel, from, to, max_travel,
                                             window, ScanMatchOptions{}, o);
    const ClosureMatch kept = match_closure(s.points, s.estimate, travel, from, to, max_travel,
                                            window, ScanMatchOptions{}, o, &cache);
    ASSERT_EQ(cache.steps.front(), from - o.submap_steps / 2);
    EXPECT_EQ(kept.tried, fresh.tried);
    EXPECT_EQ(kept.score, fresh.score) << from << " -> " << to;
    EXPECT_EQ(std::string(kept.reason), std::string(fresh.reason));
    ASSERT_EQ(kept.closure.has_value(), fresh.closure.has_value());
    if (!fresh.closure) continue;
    ++accepted;
    EXPECT_EQ(kept.closure->measured.x, fresh.closure->measured.x);
    EXPECT_EQ(kept.closure->measured.y, fresh.closure->measured.y);
    EXPECT_EQ(kept.closure->measured.theta, fresh.closure->measured.theta);
    EXPECT_EQ(kept.closure->covariance, fresh.closure->covariance);
  }
  EXPECT_GE(accepted, 4);
}

TEST(LongLinks, HoldTheHeadingTheDeadReckoningLoses) {
  const DriftedStreet s;
  const LoopClosureSearch links =
      find_long_links(s.points, s.estimate, ScanMatchOptions{}, LoopClosureOptions{});
  MappingOptions mo;
  mo.refine_odometry_calibration = false;  // a heading drift per metre would explain it too
  const RefinementSteps steps = test::odometry_steps(s.estimate);
  const std::vector<Pose2> open = motion_only_path(steps, s.estimate, SlamOptions{}, mo);
  const std::vector<Pose2> held =
      motion_only_path(steps, s.estimate, SlamOptions{}, mo, links.accepted);
  const auto lateral = [&](const std::vector<Pose2>& path) {
    return std::abs(path.back().y - s.truth.back().y);
  };
  EXPECT_GT(lateral(open), 2.0);
  EXPECT_LT(lateral(held), 0.25 * lateral(open)) << lateral(held) << " of " << lateral(open);
  EXPECT_LT(std::abs(angle_diff(held.back().theta, s.truth.back().theta)),
            0.25 * std::abs(angle_diff(open.back().theta, s.truth.back().theta)));
}

TEST(LongLinks, NoneAcrossACornerWhenTurnsAreLimitedAndNoneWhenOff) {
  const std::vector<Pose2> truth = test::drive({{0, 0}, {40, 0}, {40, 40}}, 1.0);
  const auto points = test::scans(street(), truth, {});
  LoopClosureOptions o;
  o.long_link_max_turn_rad = 0.35;
  const LoopClosureSearch links = find_long_links(points, truth, ScanMatchOptions{}, o);
  for (const LoopClosure& c : links.accepted)
    EXPECT_FALSE(c.from < 40 && c.to > 40) << c.from << " -> " << c.to;
  EXPECT_GT(links.accepted.size(), 10u);
  o.long_link_travel_m = 0.0;
  EXPECT_EQ(find_long_links(points, truth, ScanMatchOptions{}, o).candidates, 0);
  o = LoopClosureOptions{};
  o.enabled = false;
  EXPECT_EQ(find_long_links(points, truth, ScanMatchOptions{}, o).candidates, 0);
}

}  // namespace
}  // namespace parkmap
