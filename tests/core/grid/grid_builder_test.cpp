// The grid of a run (core/grid/grid_builder.h): the steps' kept surfaces or a log's scans placed
// by the final trajectory (robot pose * mounting), the map's vehicles taken out.
#include "core/grid/grid_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

// Records from memory.
class VectorSource : public ScanSource {
 public:
  explicit VectorSource(std::vector<ScanRecord> records) : records_(std::move(records)) {}
  std::optional<ScanRecord> next() override {
    if (next_ >= records_.size()) return std::nullopt;
    return records_[next_++];
  }
  const ReadStats& stats() const override { return stats_; }
  std::string name() const override { return "memory"; }

 private:
  std::vector<ScanRecord> records_;
  size_t next_ = 0;
  ReadStats stats_;
};

// A scan at time t_s of a wall along y = 3.02 seen by a sensor at `sensor` (world), 1 deg
// beams over the half plane ahead (x forward = +y of the world when the sensor heads pi/2);
// beam 0 without a return.
ScanRecord wall_scan(double t_s, const Pose2& sensor) {
  ScanRecord r;
  r.scan.t_s = t_s;
  r.scan.angle_min_rad = -kPi / 2;
  r.scan.angle_increment_rad = kPi / 180;
  for (int i = 0; i <= 180; ++i) {
    const double a = sensor.theta + r.scan.angle(i);
    const double range = std::sin(a) > 0.05 ? (3.02 - sensor.y) / std::sin(a) : 0.0;
    r.scan.ranges_m.push_back(i == 0 ? 30.0f : static_cast<float>(range));
  }
  r.scan.mark_valid_by_range();
  return r;
}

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

TEST(GridBuilder, ALogsScansArePlacedByTheTrajectoryAtTheirTimesOnceTheRobotMoved) {
  // The robot heads +y (pi/2) and stands still for 10 scans, then drives 1 m along x in 10.
  Trajectory t;
  std::vector<ScanRecord> records;
  for (int i = 0; i < 20; ++i) {
    const Pose2 p(i < 10 ? 0.0 : 0.1 * (i - 9), 0.025, kPi / 2);
    t.push_back({double(i), p});
    records.push_back(wall_scan(i, p));
  }
  GridOptions o;
  VectorSource source(records);
  const GridFromLog g = grid_from_log(source, t, {}, o);
  EXPECT_EQ(g.scans_used, 20);
  EXPECT_EQ(g.scans_outside, 0);
  // The first, then every 0.25 m: at 0.3, 0.6 and 0.9 m.
  EXPECT_EQ(g.scans_cast, 4);
  EXPECT_EQ(g.grid.at({0.5, 3.02}), GridMap::kOccupied);
  EXPECT_EQ(g.grid.at({0.5, 3.2}), GridMap::kUnknown);
  EXPECT_EQ(g.grid.at({0.5, 1.5}), GridMap::kFree);
  EXPECT_EQ(g.grid.at({0.5, -0.2}), GridMap::kUnknown);
  // Beam 0 (along +x) has no return: free up to no_return_free_m (4 m) from each sensor.
  EXPECT_EQ(g.grid.at({3.5, 0.025}), GridMap::kFree);
  EXPECT_EQ(g.grid.at({4.6, 0.025}), GridMap::kUnknown);
  o.no_return_free_m = 0.0;
  VectorSource skipped(records);
  EXPECT_EQ(grid_from_log(skipped, t, {}, o).grid.at({3.5, 0.025}), GridMap::kUnknown);

  o.scan_every_m = 0.0;
  VectorSource all(records);
  EXPECT_EQ(grid_from_log(all, t, {}, o).scans_cast, 20);
  // A scan after the trajectory's end (by more than pose_at's tolerance) is left out.
  records.push_back(wall_scan(30.0, Pose2()));
  VectorSource late(records);
  EXPECT_EQ(grid_from_log(late, t, {}, o).scans_outside, 1);
}

}  // namespace
}  // namespace parkmap
