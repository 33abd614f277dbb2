// The studio's reference map (app/studio/reference_map.h, reference_session.h): an earlier
// visit's map compared with the current one as `parkmap diff` and `parkmap bays` do, on
// hand-made maps and grids; the session compares off the calling thread and keeps only the
// newest submission.
#include "app/studio/reference_map.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "app/studio/reference_session.h"
#include "core/io/diagnostic.h"
#include "core/io/grid_files.h"
#include "core/io/map_json.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/core/revisit/revisit_grids.h"

namespace parkmap::studio {
namespace {

using test::fill_rect;
using test::make_grid;

MapVehicle vehicle(int id, double x, double y) {
  MapVehicle v;
  v.id = id;
  v.pose = Pose2(x, y, kPi / 2.0);
  v.support = 0.8;
  return v;
}

// A row of perpendicular cars at x = 0, 2.5, 5, 7.5 (one bay pitch apart) in A; in B the
// first two stayed, the third left (B's grid saw its place free), the fourth stayed, and one
// arrived at x = 10. Both grids hold the same wall (the structure that shows one frame).
struct Visits {
  VehicleMap a, b;
  GridMap grid_a, grid_b;
  Visits() {
    a.vehicles = {vehicle(1, 0, 0), vehicle(2, 2.5, 0), vehicle(3, 5, 0), vehicle(4, 7.5, 0)};
    b.vehicles = {vehicle(11, 0.05, 0), vehicle(12, 2.5, 0), vehicle(14, 7.5, 0),
                  vehicle(15, 10, 0)};
    grid_a = make_grid(0.1, {-5.0, -8.0}, 300, 160, GridMap::kFree);
    grid_b = make_grid(0.1, {-5.0, -8.0}, 300, 160, GridMap::kFree);
    // Each grid blanks its own map's cars (unknown under them).
    for (auto [g, m] : {std::pair{&grid_a, &a}, std::pair{&grid_b, &b}}) {
      for (const auto& v : m->vehicles) {
        fill_rect(*g, v.pose.translation() - Eigen::Vector2d(1.0, 2.3),
                  v.pose.translation() + Eigen::Vector2d(1.0, 2.3), GridMap::kUnknown);
      }
      fill_rect(*g, {15.0, -7.6}, {24.0, -7.0}, GridMap::kOccupied);
    }
  }
};

TEST(ReferenceMap, ComparesAsTheDiffAndBaysCommandsDo) {
  const Visits v;
  const ReferenceMap ref(v.a, v.grid_a, "A/map.json");
  const ReferenceComparison c = ref.compare(v.b, &v.grid_b);
  ASSERT_TRUE(c.diff) << c.diff_error;
  EXPECT_TRUE(c.grid_b);
  EXPECT_EQ(c.count(Change::kUnchanged), 3);
  EXPECT_EQ(c.count(Change::kLeft), 1);     // vehicle 3: B saw its place free
  EXPECT_EQ(c.count(Change::kArrived), 1);  // vehicle 15: A saw its place free
  EXPECT_EQ(c.count(Change::kMoved), 0);
  EXPECT_EQ(c.count(Change::kUnobserved), 0);
  for (const auto& ch : c.diff->changes) {
    if (ch.id_a == 3) {
      EXPECT_EQ(ch.change, Change::kLeft);
    }
    if (ch.id_b == 15) {
      EXPECT_EQ(ch.change, Change::kArrived);
    }
  }
  // One row of five bays (the union of both visits' places): B occupies four, x = 5 is free.
  ASSERT_TRUE(c.bays) << c.bays_error;
  EXPECT_EQ(c.bays_occupied, 4);
  EXPECT_EQ(c.bays_free, 1);
  EXPECT_EQ(c.bays_unknown, 0);
  for (const auto& bay : c.bays->bays) {
    if (bay.state == BayState::kFree) {
      EXPECT_NEAR(bay.box.pose.x, 5.0, 0.3);
    }
  }
}

TEST(ReferenceMap, WithoutTheCurrentGridAVehicleWithoutAMatchIsUnobserved) {
  const Visits v;
  const ReferenceMap ref(v.a, v.grid_a, "A/map.json");
  const ReferenceComparison c = ref.compare(v.b, nullptr);
  ASSERT_TRUE(c.diff) << c.diff_error;
  EXPECT_FALSE(c.grid_b);
  EXPECT_EQ(c.count(Change::kLeft), 0);
  EXPECT_EQ(c.count(Change::kUnobserved), 1);  // vehicle 3
  EXPECT_EQ(c.count(Change::kArrived), 1);     // A's grid still saw x = 10 free
}

TEST(ReferenceMap, AnEmptyCurrentMapIsARefusalNotAnException) {
  const Visits v;
  const ReferenceMap ref(v.a, v.grid_a, "A/map.json");
  const ReferenceComparison c = ref.compare(VehicleMap{}, nullptr, "B");
  EXPECT_FALSE(c.diff);
  EXPECT_NE(c.diff_error.find("B"), std::string::npos) << c.diff_error;
  EXPECT_EQ(c.count(Change::kLeft), 0);
}

TEST(ReferenceMap, LoadsTheMapAndTheGridBesideIt) {
  const Visits v;
  const std::string dir = test::temp_dir("reference_map_load");
  save_map_file(dir + "/map.json", v.a);
  save_grid_files(dir + "/grid.yaml", v.grid_a);
  const ReferenceMap ref = ReferenceMap::load(dir + "/map.json");
  EXPECT_EQ(ref.map().vehicles.size(), 4u);
  ASSERT_NE(ref.grid(), nullptr);
  EXPECT_EQ(ref.grid()->cols(), 300);
  EXPECT_EQ(ref.compare(v.b, &v.grid_b).count(Change::kLeft), 1);
  const std::string bare = test::temp_dir("reference_map_bare");
  save_map_file(bare + "/map.json", v.a);
  EXPECT_EQ(ReferenceMap::load(bare + "/map.json").grid(), nullptr);
  EXPECT_THROW(ReferenceMap::load(bare + "/missing.json"), std::exception);
}

TEST(ReferenceSession, ComparesOffTheCallingThreadTheNewestSubmission) {
  const Visits v;
  auto ref = std::make_shared<const ReferenceMap>(v.a, v.grid_a, "A/map.json");
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::pair<uint64_t, int>> results;  // (generation, left)
  std::thread::id result_thread;
  {
    ReferenceSession session(
        ref,
        [&](std::shared_ptr<const ReferenceComparison> c, uint64_t generation) {
          std::lock_guard lock(m);
          result_thread = std::this_thread::get_id();
          results.emplace_back(generation, c->count(Change::kLeft));
          cv.notify_all();
        },
        2.0);  // a period far longer than the two submissions take
    auto b = std::make_shared<const VehicleMap>(v.b);
    auto grid_b = std::make_shared<const GridMap>(v.grid_b);
    EXPECT_EQ(session.submit(b, nullptr), 1u);
    {
      std::unique_lock lock(m);
      ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(20), [&] { return !results.empty(); }));
    }
    // Within the period: both are queued, only the newest (with B's grid) is compared.
    EXPECT_EQ(session.submit(b, nullptr), 2u);
    EXPECT_EQ(session.submit(b, grid_b), 3u);
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(20), [&] { return results.size() >= 2; }));
  }
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0], std::make_pair(uint64_t{1}, 0));
  EXPECT_EQ(results[1], std::make_pair(uint64_t{3}, 1));
  EXPECT_NE(result_thread, std::this_thread::get_id());
}

// A current map in a drifted frame (B moved 3 m along x and turned 0.1 rad) with the tracking's
// transforms back: compared moved, it counts what B in A's frame counts; as given, it does not.
TEST(ReferenceSession, MovesTheLiveMapByTheTrackingsTransforms) {
  const Visits v;
  auto ref = std::make_shared<const ReferenceMap>(v.a, v.grid_a, "A/map.json");
  const Pose2 drift(3.0, 0.0, 0.1);
  VehicleMap drifted = v.b;
  for (MapVehicle& m : drifted.vehicles) {
    m.pose = drift * m.pose;
    m.first_seen_s = 1.0;
    m.last_seen_s = 3.0;
  }
  SharedPath back;
  back.push_back({0.0, Pose2()});
  back.push_back({2.0, drift.inverse()});  // the middle of every sighting
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::shared_ptr<const ReferenceComparison>> results;
  {
    ReferenceSession session(
        ref,
        [&](std::shared_ptr<const ReferenceComparison> c, uint64_t) {
          std::lock_guard lock(m);
          results.push_back(std::move(c));
          cv.notify_all();
        },
        0.0);
    auto b = std::make_shared<const VehicleMap>(drifted);
    session.submit(b, nullptr, back);
    {
      std::unique_lock lock(m);
      ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(20), [&] { return !results.empty(); }));
    }
    session.submit(b, nullptr);
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(20), [&] { return results.size() >= 2; }));
  }
  const ReferenceComparison in_a = ref->compare(v.b, nullptr);
  ASSERT_TRUE(results[0]->diff) << results[0]->diff_error;
  EXPECT_EQ(results[0]->changes, in_a.changes);
  ASSERT_TRUE(results[0]->moved_by.has_value());
  EXPECT_NEAR(results[0]->moved_by->x, drift.inverse().x, 1e-12);
  EXPECT_FALSE(results[1]->moved_by.has_value());
  EXPECT_NE(results[1]->changes, in_a.changes);
}

}  // namespace
}  // namespace parkmap::studio
