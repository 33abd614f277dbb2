// Loop-closure detection (core/graph/loop_closure.h) on ray-cast worlds with known paths: a
// drifted lap of a car park is closed, the closures measure the true relative poses and, in the
// pose graph, take the drift out; in rows of cars that repeat every 2.5 m with nothing else in
// view, no closure is accepted wherever the estimate puts the robot.
#include "core/graph/loop_closure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/geometry/angle.h"
#include "core/mapping/map_refinement.h"
#include "tests/core/graph/drive_helpers.h"

namespace parkmap {
namespace {

using test::drifted;
using test::drive;
using test::scans;

// A lap of the car park and 12 m more, one step per metre, its scans, and its dead reckoning
// with 0.0008 rad of heading error per step.
struct DriftedLap {
  std::vector<Pose2> truth =
      drive({{-20, -3}, {20, -3}, {20, 3}, {-20, 3}, {-20, -3}, {-8, -3}}, 1.0);
  std::vector<std::shared_ptr<const ScanPoints>> points = scans(test::car_park(), truth, {});
  std::vector<Pose2> estimate = drifted(truth, 0.0008);
};

TEST(LoopClosure, ClosesADriftedLapOfACarParkAtTheTrueRelativePoses) {
  const DriftedLap lap;
  const auto& [truth, points, estimate] = lap;
  const ScanMatchOptions so;
  const double end_error = (estimate.back().translation() - truth.back().translation()).norm();
  ASSERT_GT(end_error, 0.5) << "the estimate must need the closure";
  const LoopClosureSearch found = find_loop_closures(points, estimate, so, LoopClosureOptions{});
  ASSERT_GE(found.accepted.size(), 2u)
      << "candidates " << found.candidates << " low score " << found.refused_for("low_score")
      << " ambiguous " << found.refused_for("ambiguous");
  for (const LoopClosure& c : found.accepted) {
    const Pose2 t = truth[static_cast<size_t>(c.from)].between(truth[static_cast<size_t>(c.to)]);
    EXPECT_NEAR(c.measured.x, t.x, 0.05) << c.from << " -> " << c.to;
    EXPECT_NEAR(c.measured.y, t.y, 0.05) << c.from << " -> " << c.to;
    EXPECT_NEAR(angle_diff(c.measured.theta, t.theta), 0.0, 0.01) << c.from << " -> " << c.to;
    EXPECT_LT(c.ambiguity, LoopClosureOptions{}.max_ambiguity);
  }

  // In the pose graph, with the drifting odometry as the motion links, the closures bring the
  // end of the lap back onto the truth.
  const RefinementSteps steps = test::odometry_steps(estimate);
  MappingOptions mo;
  mo.refine_odometry_calibration = false;
  const std::vector<Pose2> open = motion_only_path(steps, estimate, SlamOptions{}, mo);
  const std::vector<Pose2> closed =
      motion_only_path(steps, estimate, SlamOptions{}, mo, found.accepted);
  EXPECT_NEAR((open.back().translation() - truth.back().translation()).norm(), end_error, 1e-6);
  EXPECT_LT((closed.back().translation() - truth.back().translation()).norm(), 0.15);
}

// A closure alone, with no other from the neighbouring steps implying the same correction, is
// not trusted: tried every 25 m only, the lap's closures are each alone.
TEST(LoopClosure, AClosureNeedsAnotherThatConfirmsIt) {
  const DriftedLap lap;
  const ScanMatchOptions so;
  const auto& [truth, points, estimate] = lap;
  LoopClosureOptions sparse;
  sparse.every_m = 25.0;
  const LoopClosureSearch alone = find_loop_closures(points, estimate, so, sparse);
  EXPECT_TRUE(alone.accepted.empty());
  EXPECT_GT(alone.refused_for("unconfirmed"), 0);
  // Each refused candidate is kept with its steps and reason (the studio draws them).
  EXPECT_EQ(std::count_if(alone.refused.begin(), alone.refused.end(),
                          [](const LoopCandidate& c) {
                            return std::string(c.reason) == "unconfirmed" && c.from < c.to &&
                                   c.score > 0.0;
                          }),
            alone.refused_for("unconfirmed"));
  sparse.confirm_travel_m = 0.0;
  const LoopClosureSearch unchecked = find_loop_closures(points, estimate, so, sparse);
  EXPECT_EQ(static_cast<int>(unchecked.accepted.size()), alone.refused_for("unconfirmed"));
}

// Two rows of identical cars every 2.5 m, 600 m long: from the middle no end is in range, so
// every bay looks like the next. Driven out and back; on the way back the estimate is exact,
// half a bay off or a whole bay off: a closure would be right only by luck, so none is taken.
TEST(LoopClosure, RefusesEveryClosureInRowsThatRepeatEveryBay) {
  test::World rows;
  for (double x = -300.0; x <= 300.0; x += 2.5) {
    rows.box(x, 5.5, 0.9, 2.25);
    rows.box(x, -5.5, 0.9, 2.25);
  }
  const std::vector<Pose2> truth = drive({{0, 0}, {40, 0}, {40, 0.5}, {0, 0.5}}, 1.0);
  const ScanMatchOptions so;
  const auto points = scans(rows, truth, so, 2.0 * kPi - 0.01);
  for (const double offset_m : {0.0, 1.25, 2.5}) {
    std::vector<Pose2> estimate = truth;
    for (size_t i = 0; i < estimate.size(); ++i)
      if (truth[i].y > 0.25) estimate[i].x += offset_m;  // the way back
    const LoopClosureSearch found = find_loop_closures(points, estimate, so, LoopClosureOptions{});
    EXPECT_GT(found.candidates, 5) << offset_m;
    EXPECT_TRUE(found.accepted.empty()) << offset_m << ": " << found.accepted.size();
    EXPECT_GT(found.refused_for("ambiguous"), 0) << offset_m;
    EXPECT_EQ(static_cast<int>(found.refused.size()),
              found.refused_for("low_score") + found.refused_for("ambiguous") +
                  found.refused_for("degenerate") + found.refused_for("too_few_points") +
                  found.refused_for("unconfirmed"))
        << offset_m;
    EXPECT_EQ(
        std::count_if(found.refused.begin(), found.refused.end(),
                      [](const LoopCandidate& c) { return std::string(c.reason) == "ambiguous"; }),
        found.refused_for("ambiguous"))
        << offset_m;
  }
}

TEST(LoopClosure, DisabledOrMismatchedInputFindsNothing) {
  const std::vector<Pose2> truth = drive({{-20, -3}, {20, -3}, {20, 3}, {-20, 3}, {-20, -3}}, 1.0);
  const ScanMatchOptions so;
  const auto points = scans(test::car_park(), truth, so);
  LoopClosureOptions off;
  off.enabled = false;
  EXPECT_EQ(find_loop_closures(points, truth, so, off).candidates, 0);
  std::vector<Pose2> shorter(truth.begin(), truth.end() - 1);
  EXPECT_EQ(find_loop_closures(points, shorter, so, {}).candidates, 0);
  // Steps without a scan are never candidates nor part of a submap.
  const std::vector<std::shared_ptr<const ScanPoints>> none(truth.size());
  EXPECT_EQ(find_loop_closures(none, truth, so, {}).candidates, 0);
}

}  // namespace
}  // namespace parkmap
