// app/studio/vehicle_inspector: the scans whose points fall on a map vehicle's box are listed,
// scans without a pose on the trajectory are skipped, and the tile draws the points in the
// vehicle's frame (core/io/contact_sheet.h).
#include "app/studio/vehicle_inspector.h"

#include <gtest/gtest.h>

#include <cmath>

namespace parkmap::studio {
namespace {

// A scan at t_s whose beams 0..4 hit the plane x = hit_x_m (sensor frame) at small bearings
// around 0, the others no return.
std::shared_ptr<const ScanRecord> record(double t_s, double hit_x_m) {
  ScanRecord r;
  LaserScan& s = r.scan;
  s.t_s = t_s;
  s.angle_min_rad = -0.04;
  s.angle_increment_rad = 0.02;
  s.max_range_m = 30.0;
  s.ranges_m.assign(9, 30.0f);
  for (int i = 0; i < 5; ++i)
    s.ranges_m[static_cast<size_t>(i)] = float(hit_x_m / std::cos(s.angle(i)));
  s.mark_valid_by_range();
  return std::make_shared<const ScanRecord>(std::move(r));
}

MapVehicle car_at_10() {
  MapVehicle v;
  v.id = 12;
  v.pose = Pose2(10.0, 0.0, 0.0);
  v.length_m = 4.5;
  v.width_m = 1.8;
  v.size_class = SizeClass::kCar;
  return v;
}

TEST(VehicleInspector, ListsTheScansWithPointsOnTheBox) {
  LoadedLog log;
  log.records = {record(100.0, 7.75),   // robot at the origin: the rear face at x = 7.75
                 record(101.0, 7.75),   // robot 50 m to the left: its points miss the box
                 record(102.0, 7.75),   // the robot back: on the box again
                 record(110.0, 7.75)};  // beyond the trajectory: not placed
  const Trajectory trajectory = {
      {100.0, Pose2(0.0, 0.0, 0.0)}, {101.0, Pose2(0.0, 50.0, 0.0)}, {102.0, Pose2(0.0, 0.0, 0.0)}};
  const VehicleInspection r = inspect_vehicle(log, 10, trajectory, car_at_10());
  EXPECT_EQ(r.vehicle.id, 12);
  EXPECT_EQ(r.scans_placed, 3);
  EXPECT_DOUBLE_EQ(r.t0_s, 100.0);
  ASSERT_EQ(r.scans.size(), 2u);
  EXPECT_EQ(r.scans[0].index, 0);
  EXPECT_EQ(r.scans[0].points, 5);
  EXPECT_EQ(r.scans[1].index, 2);
  EXPECT_DOUBLE_EQ(r.scans[1].t_s, 102.0);
  // Only the scans up to `last`.
  EXPECT_EQ(inspect_vehicle(log, 1, trajectory, car_at_10()).scans.size(), 1u);
  // Points 1 m short of the box (and its 0.3 m margin) are not on it.
  LoadedLog short_log;
  short_log.records = {record(100.0, 6.75)};
  EXPECT_TRUE(inspect_vehicle(short_log, 0, trajectory, car_at_10()).scans.empty());
}

TEST(VehicleInspector, TheTileDrawsThePointsInTheVehicleFrame) {
  LoadedLog log;
  log.records = {record(100.0, 7.75)};
  const Trajectory trajectory = {{100.0, Pose2(0.0, 0.0, 0.0)}};
  VehicleInspectorOptions o;
  o.tile.tile_px = 240;  // 20 px/m over [-6, 6] m
  const VehicleInspection r = inspect_vehicle(log, 0, trajectory, car_at_10(), o);
  ASSERT_EQ(r.tile.cols, 240);
  ASSERT_EQ(r.tile.rows, 240);
  // The beam at bearing 0 hits local (-2.25, 0): pixel (120 - 45, 120).
  const cv::Vec3b px = r.tile.at<cv::Vec3b>(120, 75);
  EXPECT_EQ(px, cv::Vec3b(kContactSheetPoint.b, kContactSheetPoint.g, kContactSheetPoint.r));
}

}  // namespace
}  // namespace parkmap::studio
