// The vehicle map rebuilt along the refined path (core/mapping/map_rebuild.h): a copy of a car
// one bay along that no observation lands on goes, a car the map lacks comes from its views.
#include "core/mapping/map_rebuild.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

constexpr double kBay_m = 2.5;

// A row of perpendicular bays along y = 5 m (axes across the row), car k at x = k x 2.5 m.
Pose2 bay(int k) { return Pose2(k * kBay_m, 5.0, kPi / 2.0); }

MapVehicle vehicle(int id, const Pose2& pose) {
  MapVehicle v;
  v.id = id;
  v.pose = pose;
  v.observations = 3;
  return v;
}

// A drive along y = 0 with a step every metre from x = -2 m to 14 m, each step seeing exactly
// every car of `cars` within 8 m (sensor at the robot's origin); a car whose index is in
// `measured` shows its whole 4.3 m length.
struct Drive {
  RefinementSteps steps;
  std::vector<Pose2> poses;
  std::vector<double> times;
};

Drive drive(const std::vector<int>& cars, const std::vector<int>& measured = {}) {
  Drive d;
  for (int i = 0; i <= 16; ++i) {
    auto s = std::make_shared<RefinementStep>();
    s->scan = i;
    const Pose2 robot(-2.0 + i, 0.0, 0.0);
    for (int k : cars) {
      const Pose2 local = robot.between(bay(k));
      if (local.translation().norm() > 8.0) continue;
      RefinementObservation ob;
      ob.z = {local.x, local.y, normalize_axis(local.theta)};
      ob.noise = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.02 * 0.02).asDiagonal();
      const bool whole = std::find(measured.begin(), measured.end(), k) != measured.end();
      ob.length_m = whole ? 4.3 : 4.5;
      ob.length_measured = whole;
      s->observations.push_back(ob);
    }
    d.steps.push_back(std::move(s));
    d.poses.push_back(robot);
    d.times.push_back(0.5 * i);
  }
  return d;
}

TEST(MapRebuild, CopyOneBayAlongGoesAndTheMissingCarComes) {
  // Cars in bays 0-4 and 6; the filter's map lacks bay 2's and holds a copy of bay 4's car one
  // bay along, in the empty bay 5.
  const Drive d = drive({0, 1, 2, 3, 4, 6}, {2});
  const std::vector<MapVehicle> map{vehicle(10, bay(0)), vehicle(11, bay(1)), vehicle(12, bay(3)),
                                    vehicle(13, bay(4)), vehicle(14, bay(5)), vehicle(15, bay(6))};
  const MapRebuild r =
      rebuild_map(d.steps, d.poses, d.times, map, {}, MappingOptions{}, VehicleModelOptions{});
  EXPECT_EQ(r.dropped, 1);
  EXPECT_EQ(r.added, 1);
  ASSERT_EQ(r.vehicles.size(), 6u);
  EXPECT_EQ(r.from, (std::vector<int>{0, 1, 2, 3, 5, -1}));
  const std::vector<int> ids{10, 11, 12, 13, 15, 16};
  for (size_t j = 0; j < ids.size(); ++j) EXPECT_EQ(r.vehicles[j].id, ids[j]);
  const MapVehicle& added = r.vehicles.back();
  EXPECT_NEAR(added.pose.x, 5.0, 1e-9);
  EXPECT_NEAR(added.pose.y, 5.0, 1e-9);
  EXPECT_NEAR(axis_diff(added.pose.theta, kPi / 2.0), 0.0, 1e-9);
  // Within 8 m of the steps at x = -1 .. 11 m (|x - 5| <= 6.24 m), at 1 m / 0.5 s.
  EXPECT_EQ(added.observations, 13);
  EXPECT_DOUBLE_EQ(added.first_seen_s, 0.5);
  EXPECT_DOUBLE_EQ(added.last_seen_s, 6.5);
  EXPECT_TRUE(added.length_measured);
  EXPECT_NEAR(added.length_m, 4.3, 1e-9);
  EXPECT_EQ(r.unassociated, 13);
}

TEST(MapRebuild, ARightMapStaysAsItIs) {
  const Drive d = drive({0, 1, 2});
  const std::vector<MapVehicle> map{vehicle(1, bay(0)), vehicle(2, bay(1)), vehicle(3, bay(2))};
  const MapRebuild r =
      rebuild_map(d.steps, d.poses, d.times, map, {}, MappingOptions{}, VehicleModelOptions{});
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(r.added, 0);
  EXPECT_EQ(r.unassociated, 0);
  EXPECT_EQ(r.from, (std::vector<int>{0, 1, 2}));
}

TEST(MapRebuild, ANewVehicleNeedsMinObservationsSteps) {
  // Bay 0's car seen from one step only (the first, at x = -2 m; 5.4 m away), with a second
  // view in the same step (a keyframe's): one step is one observation.
  Drive d = drive({});
  auto first = std::make_shared<RefinementStep>(*d.steps[0]);
  const Pose2 local = d.poses[0].between(bay(0));
  RefinementObservation ob;
  ob.z = {local.x, local.y, normalize_axis(local.theta)};
  ob.noise = Eigen::Matrix3d::Identity() * 0.01;
  first->observations = {ob, ob};
  d.steps[0] = first;
  MappingOptions options;
  EXPECT_EQ(rebuild_map(d.steps, d.poses, d.times, {}, {}, options, VehicleModelOptions{}).added,
            0);
  options.min_observations = 1;
  const MapRebuild r = rebuild_map(d.steps, d.poses, d.times, {}, {}, options, {});
  ASSERT_EQ(r.added, 1);
  EXPECT_EQ(r.vehicles[0].observations, 1);
  EXPECT_EQ(r.vehicles[0].id, 0);
}

TEST(MapRebuild, NoNewVehicleOnAKeptOne) {
  // Every step sees bay 1's car twice: as it is, and 0.3 rad turned (15 sigma: beyond the
  // gate, but the same place by min(f, g)). The turned views land on no vehicle; their cluster
  // overlaps the kept car and adds nothing.
  Drive d = drive({1});
  int turned = 0;
  for (auto& step : d.steps) {
    auto s = std::make_shared<RefinementStep>(*step);
    for (const RefinementObservation& ob : step->observations) {
      RefinementObservation t = ob;
      t.z.z() = normalize_axis(ob.z.z() + 0.3);
      s->observations.push_back(t);
      ++turned;
    }
    step = s;
  }
  ASSERT_GT(turned, 10);
  const MapRebuild r = rebuild_map(d.steps, d.poses, d.times, {vehicle(1, bay(1))}, {},
                                   MappingOptions{}, VehicleModelOptions{});
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(r.added, 0);
  EXPECT_EQ(r.unassociated, turned);
  ASSERT_EQ(r.vehicles.size(), 1u);
  EXPECT_EQ(r.vehicles[0].id, 1);
}

}  // namespace
}  // namespace parkmap
