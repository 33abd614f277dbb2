#include "core/revisit/map_diff.h"

#include <gtest/gtest.h>

#include "core/io/diagnostic.h"
#include "tests/core/revisit/revisit_grids.h"

namespace parkmap {
namespace {

using test::fill_rect;
using test::make_grid;

MapVehicle vehicle(int id, double x, double y, double theta = kPi / 2.0) {
  MapVehicle v;
  v.id = id;
  v.pose = Pose2(x, y, theta);
  v.support = 0.8;
  return v;
}

// A row of perpendicular cars along y = 0 at x = 0, 5, 10, 15 in A; in B the first stayed
// (5 cm off), the second moved 0.8 m, the third left, the fourth's place B did not see, and
// one arrived at x = 20. Both grids hold the same wall at x = 20-25, y = -7 (the structure
// that shows the two maps are one car park in one frame; more than 10 m from vehicle 3).
struct Visits {
  VehicleMap a, b;
  GridMap grid_a, grid_b;
  Visits() {
    a.vehicles = {vehicle(1, 0, 0), vehicle(2, 5, 0), vehicle(3, 10, 0), vehicle(4, 15, 0)};
    b.vehicles = {vehicle(11, 0.05, 0), vehicle(12, 5.8, 0), vehicle(15, 20, 0)};
    // A saw everything but its own cars free (its vehicles are unknown in its grid).
    grid_a = make_grid(0.1, {-5.0, -8.0}, 300, 160, GridMap::kFree);
    for (const auto& v : a.vehicles) {
      fill_rect(grid_a, v.pose.translation() - Eigen::Vector2d(1.0, 2.3),
                v.pose.translation() + Eigen::Vector2d(1.0, 2.3), GridMap::kUnknown);
    }
    // B saw the floor free except around x = 15 (a shadow) and under its own cars.
    grid_b = make_grid(0.1, {-5.0, -8.0}, 300, 160, GridMap::kFree);
    fill_rect(grid_b, {13.0, -8.0}, {17.0, 8.0}, GridMap::kUnknown);
    for (const auto& v : b.vehicles) {
      fill_rect(grid_b, v.pose.translation() - Eigen::Vector2d(1.0, 2.3),
                v.pose.translation() + Eigen::Vector2d(1.0, 2.3), GridMap::kUnknown);
    }
    for (GridMap* g : {&grid_a, &grid_b}) {
      fill_rect(*g, {20.0, -7.6}, {25.0, -7.0}, GridMap::kOccupied);
    }
  }
};

const MapChange& change_of_a(const MapDiff& d, int id_a) {
  for (const auto& c : d.changes) {
    if (c.id_a == id_a) return c;
  }
  throw std::runtime_error("no change for id_a " + std::to_string(id_a));
}

TEST(MapDiff, ClassifiesUnchangedMovedLeftArrivedAndUnobserved) {
  const Visits v;
  const MapDiff d = diff_maps(v.a, &v.grid_a, v.b, &v.grid_b, {}, "A", "B");
  ASSERT_EQ(d.changes.size(), 5u);
  EXPECT_EQ(change_of_a(d, 1).change, Change::kUnchanged);
  EXPECT_EQ(change_of_a(d, 1).id_b, 11);
  EXPECT_NEAR(change_of_a(d, 1).pose.x, 0.05, 1e-12);  // B's pose
  EXPECT_EQ(change_of_a(d, 2).change, Change::kMoved);
  EXPECT_EQ(change_of_a(d, 2).id_b, 12);
  EXPECT_EQ(change_of_a(d, 3).change, Change::kLeft);
  EXPECT_NEAR(change_of_a(d, 3).confidence, 0.8, 1e-12);  // all free x support
  EXPECT_EQ(change_of_a(d, 4).change, Change::kUnobserved);
  EXPECT_EQ(d.changes.back().change, Change::kArrived);
  EXPECT_EQ(d.changes.back().id_b, 15);
  EXPECT_EQ(d.changes.back().id_a, -1);
  EXPECT_EQ(d.count(Change::kUnchanged), 1);
  EXPECT_EQ(d.count(Change::kUnobserved), 1);
}

TEST(MapDiff, TolerancesDecideUnchangedAgainstMoved) {
  const Visits v;
  MapDiffOptions wide;
  wide.unchanged_distance_m = 1.0;
  const MapDiff d = diff_maps(v.a, &v.grid_a, v.b, &v.grid_b, wide, "A", "B");
  EXPECT_EQ(change_of_a(d, 2).change, Change::kUnchanged);
  // A turn beyond the angle tolerance in place: moved.
  VehicleMap b = v.b;
  b.vehicles[0].pose.theta = kPi / 2.0 - deg2rad(20.0);
  EXPECT_EQ(change_of_a(diff_maps(v.a, &v.grid_a, b, &v.grid_b, {}, "A", "B"), 1).change,
            Change::kMoved);
  // Beyond the same-bay distance: another vehicle, not a move (3 left, arrived there).
  MapDiffOptions narrow;
  narrow.same_bay_distance_m = 0.6;
  const MapDiff n = diff_maps(v.a, &v.grid_a, v.b, &v.grid_b, narrow, "A", "B");
  EXPECT_EQ(change_of_a(n, 2).id_b, -1);
  EXPECT_EQ(n.count(Change::kMoved), 0);
}

TEST(MapDiff, ACarMovesAgainstItsNeighboursNotWithADriftingMap) {
  // B's map drifted 0.7 m along the row against A's; the fourth car also moved 0.58 m more.
  VehicleMap a, b;
  for (int k = 0; k < 6; ++k) {
    a.vehicles.push_back(vehicle(k + 1, 2.5 * k, 0));
    b.vehicles.push_back(vehicle(k + 11, 2.5 * k + 0.7 + (k == 3 ? 0.3 : 0.0), k == 3 ? 0.5 : 0));
  }
  const MapDiff d = diff_maps(a, nullptr, b, nullptr, {}, "A", "B");
  EXPECT_EQ(d.count(Change::kUnchanged), 5);
  EXPECT_EQ(d.count(Change::kMoved), 1);
  EXPECT_EQ(change_of_a(d, 4).change, Change::kMoved);
  // Without the drift correction every car is 0.7 m off: all moved.
  MapDiffOptions raw;
  raw.drift_radius_m = 0.0;
  EXPECT_EQ(diff_maps(a, nullptr, b, nullptr, raw, "A", "B").count(Change::kMoved), 6);
}

TEST(MapDiff, WithoutTheOtherGridNothingIsLeftOrArrived) {
  const Visits v;
  const MapDiff d = diff_maps(v.a, nullptr, v.b, nullptr, {}, "A", "B");
  EXPECT_EQ(d.count(Change::kLeft), 0);
  EXPECT_EQ(d.count(Change::kArrived), 0);
  EXPECT_EQ(d.count(Change::kUnobserved), 3);
  EXPECT_EQ(d.count(Change::kUnchanged), 1);
  // Only A's grid: arrivals can be told, departures not. No structure can be compared, so it
  // takes enough unchanged vehicles (here 1) to trust the common frame.
  EXPECT_THROW(diff_maps(v.a, &v.grid_a, v.b, nullptr, {}, "A", "B"), InputError);
  MapDiffOptions trusting;
  trusting.min_unchanged = 1;
  const MapDiff half = diff_maps(v.a, &v.grid_a, v.b, nullptr, trusting, "A", "B");
  EXPECT_EQ(half.count(Change::kArrived), 1);
  EXPECT_EQ(half.count(Change::kLeft), 0);
}

TEST(MapDiff, AVehicleInAShadowOrUnderAnUndetectedCarIsNotLeft) {
  Visits v;
  // B's grid holds an occupied outline where vehicle 3 stands (B did not detect it).
  fill_rect(v.grid_b, {9.0, -2.3}, {11.0, 2.3}, GridMap::kUnknown);
  fill_rect(v.grid_b, {9.0, -2.3}, {11.0, -2.2}, GridMap::kOccupied);
  const MapDiff d = diff_maps(v.a, &v.grid_a, v.b, &v.grid_b, {}, "A", "B");
  EXPECT_EQ(change_of_a(d, 3).change, Change::kUnobserved);
  EXPECT_EQ(d.count(Change::kLeft), 0);
}

TEST(MapDiff, WhereTheGridsDisagreeLocallyNothingIsLeft) {
  Visits v;
  // A 3 m wall of A 6 m behind vehicle 3 (60 cells: too few for the whole-map check; beyond
  // the 2 m the checks leave around vehicles) that B sees as free floor: the maps drifted
  // apart there.
  fill_rect(v.grid_a, {8.5, 6.0}, {11.5, 6.2}, GridMap::kOccupied);
  const MapDiff d = diff_maps(v.a, &v.grid_a, v.b, &v.grid_b, {}, "A", "B");
  EXPECT_EQ(change_of_a(d, 3).change, Change::kUnobserved);
  // The same wall in B: left again.
  fill_rect(v.grid_b, {8.5, 6.0}, {11.5, 6.2}, GridMap::kOccupied);
  EXPECT_EQ(change_of_a(diff_maps(v.a, &v.grid_a, v.b, &v.grid_b, {}, "A", "B"), 3).change,
            Change::kLeft);
}

TEST(MapDiff, RefusesMapsWithNothingInCommon) {
  Visits v;
  // No structure in common (the wall gone from both) and B's vehicles nowhere near A's.
  for (GridMap* g : {&v.grid_a, &v.grid_b})
    fill_rect(*g, {20.0, -7.6}, {25.0, -7.0}, GridMap::kFree);
  for (auto& veh : v.b.vehicles) veh.pose.y += 3.0;
  try {
    diff_maps(v.a, &v.grid_a, v.b, &v.grid_b, {}, "A/map.json", "B/map.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing shows they are one car park"), std::string::npos)
        << e.what();
  }
  // Without grids nothing can be called left or arrived: no need to refuse.
  const MapDiff d = diff_maps(v.a, nullptr, v.b, nullptr, {}, "A", "B");
  EXPECT_EQ(d.count(Change::kLeft) + d.count(Change::kArrived), 0);
}

TEST(MapDiff, RefusesEmptyMapsAndGridsOfAnotherCarPark) {
  const Visits v;
  VehicleMap empty;
  try {
    diff_maps(v.a, nullptr, empty, nullptr, {}, "A/map.json", "B/map.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("B/map.json: no vehicles"), std::string::npos);
  }
  // A's walls (a long wall at y = 6) fall on B's free floor.
  GridMap walled = v.grid_a;
  fill_rect(walled, {-5.0, 6.0}, {25.0, 6.2}, GridMap::kOccupied);
  try {
    diff_maps(v.a, &walled, v.b, &v.grid_b, {}, "A/map.json", "B/map.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("do not show one car park"), std::string::npos);
  }
  // The same wall in both: accepted.
  GridMap walled_b = v.grid_b;
  fill_rect(walled_b, {-5.0, 6.0}, {25.0, 6.2}, GridMap::kOccupied);
  EXPECT_NO_THROW(diff_maps(v.a, &walled, v.b, &walled_b, {}, "A", "B"));
}

}  // namespace
}  // namespace parkmap
