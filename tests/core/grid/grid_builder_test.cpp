// The grid of a run (core/grid/grid_builder.h): the steps' kept surfaces placed by the final
// trajectory (robot pose * mounting), the map's vehicles taken out.
#include "core/grid/grid_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

// A wall along y = 3.02 from x = -4 to 4 seen from the robot, in the robot frame of `robot`.
std::shared_ptr<const ScanPoints> wall_points(const Pose2& robot) {
  auto p = std::make_shared<ScanPoints>();
  p->outline = {{robot.inverse_transform({-4.0, 3.02}), robot.inverse_transform({4.0, 3.02})}};
  return p;
}

RefinementSteps steps_along(const Trajectory& t, const Pose2& mount) {
  RefinementSteps steps;
  for (size_t i = 0; i < t.size(); ++i) {
    auto s = std::make_shared<RefinementStep>();
    s->scan = static_cast<int64_t>(i);
    s->sensor_in_robot = mount;
    s->scan_points = wall_points(t[i].pose);
    steps.push_back(s);
  }
  return steps;
}

TEST(GridBuilder, StepsArePlacedByTheFinalTrajectoryAndTheirMounting) {
  Trajectory t;
  for (int i = 0; i < 6; ++i) t.push_back({double(i), Pose2(-1.0 + 0.4 * i, 0.0, kPi / 2)});
  GridOptions o;
  o.miss_log_odds = 2.0;  // one miss makes a cell free
  const auto g = grid_from_steps(steps_along(t, Pose2(0.3, 0.0, 0.0)), t, {}, o);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->at({0.0, 3.02}), GridMap::kOccupied);
  EXPECT_EQ(g->at({0.0, 3.2}), GridMap::kUnknown);
  // The sensor sits 0.3 m ahead of the robot (along +y here): the ray starts at y = 0.3.
  EXPECT_EQ(g->at({-0.5, 1.5}), GridMap::kFree);
  EXPECT_EQ(g->at({-0.58, 0.2}), GridMap::kUnknown);
  EXPECT_EQ(g->at({-0.58, 0.32}), GridMap::kFree);
}

TEST(GridBuilder, NoKeptPointsIsNoGrid) {
  const Trajectory t = {{0.0, Pose2()}};
  RefinementSteps steps = {std::make_shared<RefinementStep>()};
  EXPECT_FALSE(grid_from_steps(steps, t, {}, GridOptions{}));
}

TEST(GridBuilder, VehiclesAreNotStaticStructure) {
  // A wall and, in front of it, a car whose outline was hit.
  Trajectory t;
  for (int i = 0; i < 6; ++i) t.push_back({double(i), Pose2(-1.0 + 0.4 * i, 0.0, 0.0)});
  RefinementSteps steps = steps_along(t, Pose2());
  MapVehicle car;
  car.pose = Pose2(3.0, 1.5, 0.0);
  car.length_m = 4.5;
  car.width_m = 1.8;
  for (auto& s : steps) {
    auto p = std::make_shared<ScanPoints>(*s->scan_points);
    const Pose2 robot = t[static_cast<size_t>(s->scan)].pose;
    p->outline.push_back(
        {robot.inverse_transform({0.8, 0.62}), robot.inverse_transform({5.2, 0.62})});
    auto copy = std::make_shared<RefinementStep>(*s);
    copy->scan_points = p;
    s = copy;
  }
  const GridOptions o;
  const auto kept = grid_from_steps(steps, t, {}, o);
  ASSERT_TRUE(kept);
  EXPECT_EQ(kept->at({3.0, 0.62}), GridMap::kOccupied);
  const auto cleared = grid_from_steps(steps, t, {car}, o);
  ASSERT_TRUE(cleared);
  EXPECT_EQ(cleared->at({3.0, 0.62}), GridMap::kUnknown);
  EXPECT_EQ(cleared->at({1.0, 0.62}), GridMap::kUnknown);
  // The wall behind it stays (0.3 m beyond the box and its margin), outside the box too.
  EXPECT_EQ(cleared->at({-3.0, 3.02}), GridMap::kOccupied);
  EXPECT_EQ(cleared->at({3.0, 3.02}), GridMap::kOccupied) << "beyond the box and its margin";
  EXPECT_EQ(cleared->at({-0.5, 0.62}), GridMap::kFree);
}

}  // namespace
}  // namespace parkmap
