#include "core/sim/revisit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/io/diagnostic.h"
#include "core/sim/presets.h"
#include "core/sim/simulator.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

SimOptions short_run() {
  SimOptions o;
  o.scans = 20;
  return o;
}

// The first visit's truth of a preset, as the simulator lists it (world frame).
Truth first_visit(const Layout& layout, uint64_t seed) {
  return Simulator(layout, short_run(), seed).truth_vehicles();
}

// The revisit's truth (world frame) for the given churn; `seed` drives the churn and the scanner.
Truth revisit_truth(const Layout& layout, const Truth& first, double churn, uint64_t seed,
                    RevisitScene* record = nullptr) {
  const RevisitScene r = make_revisit(layout, Simulator::world_in_layout(layout, short_run()),
                                      first, {churn, seed}, "t1.json");
  if (record) *record = r;
  Truth t = Simulator(layout, short_run(), seed, &r.scene).truth_vehicles();
  t.revisit = r.record;
  return t;
}

TEST(SceneBays, PerpendicularBayBoxIsTheMeanCarsPlaceWithThePitchAsWidth) {
  Layout l;
  ParkingRow r = ParkingRow::of_style(BayStyle::kPerpendicular);
  r.start = {0.0, 0.0};
  r.heading_rad = 0.0;
  r.bays = 3;
  r.side = +1;
  r.back_gap_m = 0.3;
  l.rows.push_back(r);
  const Scene s = build_scene(l, 1);
  ASSERT_EQ(s.bays.size(), 3u);
  // Mean car 4.5 x 1.8: centre 0.3 + 2.25 from the reference line, bay k at (k + 0.5) pitches.
  EXPECT_NEAR(s.bays[1].box.pose.x, 1.5 * 2.5, 1e-9);
  EXPECT_NEAR(s.bays[1].box.pose.y, 2.55, 1e-9);
  EXPECT_NEAR(s.bays[1].box.pose.theta, kPi / 2.0, 1e-9);
  EXPECT_NEAR(s.bays[1].box.length_m, 5.2, 1e-9);
  EXPECT_NEAR(s.bays[1].box.width_m, 2.5, 1e-9);
  EXPECT_EQ(s.bays[2].row, 0);
  EXPECT_EQ(s.bays[2].index, 2);
  for (const auto& b : s.bays) {
    if (b.car < 0) continue;
    const OrientedBox& car = s.cars[static_cast<size_t>(b.car)].box;
    EXPECT_LT((car.pose.translation() - b.box.pose.translation()).norm(), 1.0);
  }
}

TEST(Revisit, ChurnZeroKeepsEveryCarExactlyAndTheFrame) {
  const Layout layout = preset_layout("surface-lot");
  const Truth first = first_visit(layout, 3);
  ASSERT_FALSE(first.bays.empty());
  const Truth again = revisit_truth(layout, first, 0.0, 11);
  ASSERT_EQ(again.vehicles.size(), first.vehicles.size());
  for (size_t i = 0; i < first.vehicles.size(); ++i) {
    EXPECT_NEAR(again.vehicles[i].pose.x, first.vehicles[i].pose.x, 1e-9);
    EXPECT_NEAR(again.vehicles[i].pose.y, first.vehicles[i].pose.y, 1e-9);
    EXPECT_NEAR(normalize_axis(again.vehicles[i].pose.theta - first.vehicles[i].pose.theta), 0.0,
                1e-9);
    EXPECT_EQ(again.vehicles[i].length_m, first.vehicles[i].length_m);
    EXPECT_EQ(again.dark[i], first.dark[i]);
  }
  // Same frame: the bays (layout geometry) land on the first visit's.
  ASSERT_EQ(again.bays.size(), first.bays.size());
  for (size_t k = 0; k < first.bays.size(); ++k) {
    EXPECT_NEAR(
        (again.bays[k].box.pose.translation() - first.bays[k].box.pose.translation()).norm(), 0.0,
        1e-9);
    EXPECT_EQ(again.bays[k].vehicle >= 0, first.bays[k].vehicle >= 0);
  }
  EXPECT_TRUE(again.revisit->left.empty());
  EXPECT_TRUE(again.revisit->arrived.empty());
  EXPECT_EQ(again.revisit->stayed.size(), first.vehicles.size());
}

TEST(Revisit, ChurnOneSwapsEveryCarForTheEmptyBays) {
  const Layout layout = preset_layout("garage");
  const Truth first = first_visit(layout, 2);
  int empty = 0;
  for (const auto& b : first.bays) empty += b.vehicle < 0 ? 1 : 0;
  ASSERT_GT(empty, 0);
  const Truth again = revisit_truth(layout, first, 1.0, 5);
  EXPECT_EQ(again.revisit->left.size(), first.vehicles.size());
  EXPECT_TRUE(again.revisit->stayed.empty());
  EXPECT_EQ(static_cast<int>(again.revisit->arrived.size()), empty);
  ASSERT_EQ(again.bays.size(), first.bays.size());
  for (size_t k = 0; k < first.bays.size(); ++k) {
    EXPECT_NE(again.bays[k].vehicle >= 0, first.bays[k].vehicle >= 0) << "bay " << k;
  }
}

TEST(Revisit, ChurnIsTheFractionThatLeavesAndFills) {
  const Layout layout = preset_layout("garage");
  int cars = 0, left = 0, empty = 0, arrived = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const Truth first = first_visit(layout, seed);
    RevisitScene r;
    revisit_truth(layout, first, 0.3, seed, &r);
    cars += static_cast<int>(first.vehicles.size());
    left += static_cast<int>(r.record.left.size());
    for (const auto& b : first.bays) empty += b.vehicle < 0 ? 1 : 0;
    arrived += static_cast<int>(r.record.arrived.size());
  }
  // About 230 cars and 60 empty bays: 0.3 within a few standard deviations.
  EXPECT_NEAR(static_cast<double>(left) / cars, 0.3, 0.08);
  EXPECT_NEAR(static_cast<double>(arrived) / empty, 0.3, 0.15);
}

TEST(Revisit, RefusesATruthOfAnotherLayoutOrFrameOrWithoutBays) {
  const Layout layout = preset_layout("surface-lot");
  const Pose2 frame = Simulator::world_in_layout(layout, short_run());
  const Truth other = first_visit(preset_layout("garage"), 1);
  EXPECT_THROW(make_revisit(layout, frame, other, {}, "t1.json"), InputError);
  Layout shifted = layout;
  for (auto& w : shifted.path.waypoints) w.position.x() += 0.5;  // the drive starts elsewhere
  const Truth moved = first_visit(shifted, 1);
  try {
    make_revisit(layout, frame, moved, {}, "t1.json");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t1.json: bays[0]"), std::string::npos) << e.what();
  }
  Truth no_bays = first_visit(layout, 1);
  no_bays.bays.clear();
  EXPECT_THROW(make_revisit(layout, frame, no_bays, {}, "t1.json"), InputError);
  EXPECT_THROW(make_revisit(layout, frame, first_visit(layout, 1), {1.5, 1}, "t1.json"),
               InputError);
}

TEST(Revisit, TruthFileKeepsBaysDarkAndTheRevisitRecord) {
  const Layout layout = preset_layout("surface-lot");
  const Truth first = first_visit(layout, 4);
  Truth again = revisit_truth(layout, first, 0.5, 2);
  again.revisit->of = "t1.json";
  const std::string path = test::binary_dir() + "/revisit_truth_test.json";
  save_truth_file(path, again);
  const Truth back = load_truth_file(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.bays.size(), again.bays.size());
  for (size_t k = 0; k < back.bays.size(); ++k) {
    EXPECT_EQ(back.bays[k].vehicle, again.bays[k].vehicle);
    EXPECT_EQ(back.bays[k].row, again.bays[k].row);
    EXPECT_NEAR(back.bays[k].box.pose.x, again.bays[k].box.pose.x, 1e-4);
  }
  EXPECT_EQ(back.dark, again.dark);
  ASSERT_TRUE(back.revisit.has_value());
  EXPECT_EQ(back.revisit->of, "t1.json");
  EXPECT_EQ(back.revisit->left, again.revisit->left);
  EXPECT_EQ(back.revisit->arrived, again.revisit->arrived);
  EXPECT_EQ(back.revisit->stayed, again.revisit->stayed);
  EXPECT_DOUBLE_EQ(back.revisit->churn, 0.5);
}

}  // namespace
}  // namespace parkmap
