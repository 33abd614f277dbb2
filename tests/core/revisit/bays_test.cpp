#include "core/revisit/bays.h"

#include <gtest/gtest.h>

#include "core/io/diagnostic.h"
#include "tests/core/revisit/revisit_grids.h"

namespace parkmap {
namespace {

using test::fill_rect;
using test::make_grid;

VehicleMap cars_at(const std::vector<double>& xs, double y = 0.0, double theta = kPi / 2.0,
                   int first_id = 1) {
  VehicleMap m;
  for (double x : xs) {
    MapVehicle v;
    v.id = first_id++;
    v.pose = Pose2(x, y, theta);
    m.vehicles.push_back(v);
  }
  return m;
}

const Bay* bay_near(const BayLayout& b, double x, double y) {
  for (const auto& bay : b.bays) {
    if ((bay.box.pose.translation() - Eigen::Vector2d(x, y)).norm() < 0.3) return &bay;
  }
  return nullptr;
}

TEST(Bays, APerpendicularRowWithAGapHasOneFreeBayThere) {
  const VehicleMap m = cars_at({0.0, 2.5, 5.0, 10.0, 12.5});
  const BayLayout b = infer_bays({m}, {}, {}, {"map.json"});
  ASSERT_EQ(b.rows.size(), 1u);
  EXPECT_NEAR(b.rows[0].pitch_m, 2.5, 0.01);
  ASSERT_EQ(b.bays.size(), 6u);
  EXPECT_EQ(b.rows[0].occupied, 5);
  EXPECT_EQ(b.rows[0].free, 1);
  const Bay* gap = bay_near(b, 7.5, 0.0);
  ASSERT_NE(gap, nullptr);
  EXPECT_EQ(gap->state, BayState::kFree);
  EXPECT_EQ(gap->vehicle_id, -1);
  EXPECT_NEAR(gap->box.width_m, 2.5, 0.01);
  EXPECT_NEAR(gap->box.length_m, 4.5, 1e-9);
  EXPECT_NEAR(std::abs(normalize_axis(gap->box.pose.theta - kPi / 2.0)), 0.0, 1e-6);
  EXPECT_EQ(bay_near(b, 10.0, 0.0)->vehicle_id, 4);
  // No bay beyond the row's ends.
  EXPECT_EQ(bay_near(b, -2.5, 0.0), nullptr);
  EXPECT_EQ(bay_near(b, 15.0, 0.0), nullptr);
}

TEST(Bays, WithAGridTheGapIsFreeOnlyWhereTheGridSawIt) {
  const VehicleMap m = cars_at({0.0, 2.5, 5.0, 10.0, 12.5});
  GridMap seen = make_grid(0.1, {-5.0, -5.0}, 250, 100, GridMap::kFree);
  const BayLayout free = infer_bays({m}, {&seen}, {}, {"map.json"});
  EXPECT_EQ(free.rows[0].free, 1);
  EXPECT_EQ(free.unseen, 0);
  GridMap unseen = seen;
  fill_rect(unseen, {6.0, -3.0}, {9.0, 3.0}, GridMap::kUnknown);
  const BayLayout left_out = infer_bays({m}, {&unseen}, {}, {"map.json"});
  EXPECT_EQ(left_out.bays.size(), 5u);
  EXPECT_EQ(left_out.unseen, 1);
  EXPECT_EQ(bay_near(left_out, 7.5, 0.0), nullptr);
}

TEST(Bays, NoBayInventedInAGapOfMoreThanMaxGapBaysOrOfNoWholePitch) {
  const BayLayout wide = infer_bays({cars_at({0.0, 2.5, 5.0, 25.0, 27.5})}, {}, {}, {"m"});
  for (const auto& bay : wide.bays) EXPECT_EQ(bay.state, BayState::kOccupied);
  EXPECT_EQ(wide.bays.size(), 5u);
  // Six at a pitch of 2.5, then a gap of 1.6 pitches: a break in the row, no bay in it.
  const BayLayout odd =
      infer_bays({cars_at({0.0, 2.5, 5.0, 7.5, 10.0, 12.5, 16.5, 19.0})}, {}, {}, {"m"});
  EXPECT_EQ(odd.rows.size(), 2u);
  EXPECT_EQ(odd.bays.size(), 8u);
  for (const auto& bay : odd.bays) EXPECT_EQ(bay.state, BayState::kOccupied);
}

TEST(Bays, SeveralMapsGiveTheUnionAndTheLastMapsState) {
  const VehicleMap first = cars_at({0.0, 2.5, 5.0}, 0.0, kPi / 2.0, 1);
  const VehicleMap now = cars_at({5.05, 7.5}, 0.0, kPi / 2.0, 21);
  const BayLayout b = infer_bays({first, now}, {}, {}, {"now.json"});
  ASSERT_EQ(b.bays.size(), 4u);
  // No grid for the last map, and bays 0 and 1 are not between two of its vehicles: it may not
  // have seen them.
  EXPECT_EQ(bay_near(b, 0.0, 0.0)->state, BayState::kUnknown);
  EXPECT_EQ(bay_near(b, 2.5, 0.0)->state, BayState::kUnknown);
  EXPECT_EQ(bay_near(b, 5.0, 0.0)->vehicle_id, 21);
  EXPECT_EQ(bay_near(b, 7.5, 0.0)->vehicle_id, 22);
  // The current grid did not see bay 0: unknown, not free.
  GridMap g = make_grid(0.1, {-5.0, -5.0}, 200, 100, GridMap::kFree);
  fill_rect(g, {-2.0, -3.0}, {1.0, 3.0}, GridMap::kUnknown);
  const BayLayout seen = infer_bays({first, now}, {nullptr, &g}, {}, {"now.json"});
  EXPECT_EQ(bay_near(seen, 0.0, 0.0)->state, BayState::kUnknown);
  EXPECT_EQ(bay_near(seen, 2.5, 0.0)->state, BayState::kFree);
}

TEST(Bays, AngledAndParallelRowsGetTheirPitchAndBaySize) {
  // 60 deg bays: pitch 2.5 / sin 60 along the row, 2.5 across the axes.
  const double p = 2.5 / std::sin(deg2rad(60.0));
  const BayLayout angled =
      infer_bays({cars_at({0.0, p, 2 * p, 4 * p}, 0.0, deg2rad(60.0))}, {}, {}, {"m"});
  ASSERT_EQ(angled.rows.size(), 1u);
  EXPECT_NEAR(angled.rows[0].pitch_m, p, 0.01);
  ASSERT_EQ(angled.bays.size(), 5u);
  EXPECT_NEAR(angled.bays[3].box.width_m, 2.5, 0.01);
  EXPECT_EQ(angled.bays[3].state, BayState::kFree);
  const BayLayout parallel = infer_bays({cars_at({0.0, 6.0, 18.0}, 0.0, 0.0)}, {}, {}, {"m"});
  ASSERT_EQ(parallel.rows.size(), 1u);
  EXPECT_NEAR(parallel.rows[0].pitch_m, 6.0, 0.01);
  ASSERT_EQ(parallel.bays.size(), 4u);
  EXPECT_NEAR(parallel.bays[2].box.length_m, 6.0, 0.01);
  EXPECT_EQ(parallel.bays[2].state, BayState::kFree);
}

TEST(Bays, BackToBackAndFacingRowsStayApart) {
  VehicleMap m = cars_at({0.0, 2.5, 5.0, 7.5}, 0.0);
  const VehicleMap back = cars_at({0.0, 2.5, 7.5}, 5.1, kPi / 2.0, 10);
  const VehicleMap facing = cars_at({0.0, 5.0, 7.5}, -11.0, kPi / 2.0, 20);
  m.vehicles.insert(m.vehicles.end(), back.vehicles.begin(), back.vehicles.end());
  m.vehicles.insert(m.vehicles.end(), facing.vehicles.begin(), facing.vehicles.end());
  const BayLayout b = infer_bays({m}, {}, {}, {"m"});
  ASSERT_EQ(b.rows.size(), 3u);
  int free = 0;
  for (const auto& r : b.rows) free += r.free;
  EXPECT_EQ(free, 2);  // x = 5 behind, x = 2.5 across the aisle
  EXPECT_EQ(bay_near(b, 5.0, 5.1)->state, BayState::kFree);
  EXPECT_EQ(bay_near(b, 2.5, -11.0)->state, BayState::kFree);
}

TEST(Bays, MapsOfAnotherCarParkAreRefused) {
  const VehicleMap first = cars_at({0.0, 2.5, 5.0}), now = cars_at({0.0, 2.5});
  GridMap walled = make_grid(0.1, {-5.0, -8.0}, 200, 160, GridMap::kFree);
  fill_rect(walled, {-5.0, 6.0}, {15.0, 6.2}, GridMap::kOccupied);  // 2 m clear of the cars
  const GridMap open = make_grid(0.1, {-5.0, -8.0}, 200, 160, GridMap::kFree);
  try {
    infer_bays({first, now}, {&walled, &open}, {}, {"A.json", "B.json"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("A.json and B.json do not show one car park"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(infer_bays({first, now}, {&walled, &walled}, {}, {"A.json", "B.json"}));
}

TEST(Bays, AVehicleWithoutAlignedNeighbourGetsNoBay) {
  VehicleMap m = cars_at({0.0, 2.5, 5.0});
  m.vehicles.push_back(cars_at({30.0}, 10.0, 0.3, 9).vehicles.front());
  const BayLayout b = infer_bays({m}, {}, {}, {"m"});
  EXPECT_EQ(b.lone, 1);
  EXPECT_EQ(b.bays.size(), 3u);
  EXPECT_EQ(b.rows.size(), 1u);
  EXPECT_EQ(bay_near(b, 30.0, 10.0), nullptr);
}

TEST(Bays, NoVehiclesIsAnError) {
  EXPECT_THROW(infer_bays({VehicleMap{}}, {}, {}, {"empty.json"}), InputError);
}

}  // namespace
}  // namespace parkmap
