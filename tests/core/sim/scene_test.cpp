#include "core/sim/scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/presets.h"

namespace parkmap {
namespace {

Layout one_row(BayStyle style, int bays, double occupancy) {
  Layout l;
  ParkingRow r = ParkingRow::of_style(style);
  r.start = {2.0, 3.0};
  r.heading_rad = deg2rad(30.0);
  r.bays = bays;
  r.side = +1;
  r.occupancy = occupancy;
  l.rows.push_back(r);
  return l;
}

TEST(Scene, PerpendicularRowWithoutJitterPutsCarsInTheBayCentres) {
  Layout l = one_row(BayStyle::kPerpendicular, 6, 1.0);
  l.cars.position_jitter_m = 0.0;
  l.cars.angle_jitter_rad = 0.0;
  const Scene s = build_scene(l, 5);
  ASSERT_EQ(s.cars.size(), 6u);
  const ParkingRow& r = l.rows[0];
  const Eigen::Vector2d u(std::cos(r.heading_rad), std::sin(r.heading_rad)), n(-u.y(), u.x());
  for (size_t i = 0; i < s.cars.size(); ++i) {
    const SceneCar& c = s.cars[i];
    const Eigen::Vector2d expect =
        r.start + (i + 0.5) * r.pitch_m * u + (r.back_gap_m + 0.5 * c.box.length_m) * n;
    EXPECT_NEAR((c.box.pose.translation() - expect).norm(), 0.0, 1e-9) << i;
    EXPECT_NEAR(axis_diff(c.box.pose.theta, r.heading_rad + kPi / 2), 0.0, 1e-12);
    EXPECT_GT(c.box.pose.theta, -kPi / 2);  // stored modulo pi in (-pi/2, pi/2]
    EXPECT_LE(c.box.pose.theta, kPi / 2);
  }
}

TEST(Scene, AngledAndParallelRowsKeepTheirNearestCornerAtTheGap) {
  for (BayStyle style : {BayStyle::kAngled, BayStyle::kParallel}) {
    Layout l = one_row(style, 5, 1.0);
    l.cars.position_jitter_m = 0.0;
    l.cars.angle_jitter_rad = 0.0;
    const Scene s = build_scene(l, 9);
    ASSERT_EQ(s.cars.size(), 5u);
    const ParkingRow& r = l.rows[0];
    const Eigen::Vector2d u(std::cos(r.heading_rad), std::sin(r.heading_rad)), n(-u.y(), u.x());
    for (const auto& c : s.cars) {
      double nearest = 1e9;
      for (const auto& k : c.box.corners()) nearest = std::min(nearest, (k - r.start).dot(n));
      EXPECT_NEAR(nearest, r.back_gap_m, 1e-9);
      EXPECT_NEAR(std::abs(axis_diff(c.box.pose.theta, r.heading_rad)), r.car_angle_rad, 1e-9);
    }
  }
}

TEST(Scene, CarSizesOccupancyPaintAndClearanceFollowThePopulation) {
  Layout l = one_row(BayStyle::kPerpendicular, 400, 0.7);
  int cars = 0, dark = 0;
  double sum_len = 0.0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Scene s = build_scene(l, seed);
    for (size_t i = 0; i < s.cars.size(); ++i) {
      const OrientedBox& b = s.cars[i].box;
      EXPECT_GE(b.length_m, 3.8);
      EXPECT_LE(b.length_m, 5.2);
      EXPECT_GE(b.width_m, 1.6);
      EXPECT_LE(b.width_m, 2.0);
      sum_len += b.length_m;
      dark += s.cars[i].dark ? 1 : 0;
      if (i > 0) {  // neighbours never touch
        EXPECT_EQ(area(convex_intersection(b.polygon(), s.cars[i - 1].box.polygon())), 0.0);
      }
    }
    cars += static_cast<int>(s.cars.size());
  }
  EXPECT_NEAR(cars / 2000.0, 0.7, 0.03);         // occupancy
  EXPECT_NEAR(dark / double(cars), 0.15, 0.03);  // dark paint
  EXPECT_NEAR(sum_len / cars, 4.5, 0.05);
}

TEST(Scene, SameSeedSameSceneOtherSeedOther) {
  const Layout l = preset_layout("garage");
  const Scene a = build_scene(l, 3), b = build_scene(l, 3), c = build_scene(l, 4);
  ASSERT_EQ(a.cars.size(), b.cars.size());
  for (size_t i = 0; i < a.cars.size(); ++i) {
    EXPECT_EQ(a.cars[i].box.pose.x, b.cars[i].box.pose.x);
    EXPECT_EQ(a.cars[i].box.length_m, b.cars[i].box.length_m);
  }
  bool differs = a.cars.size() != c.cars.size();
  for (size_t i = 0; !differs && i < a.cars.size(); ++i)
    differs = a.cars[i].box.pose.x != c.cars[i].box.pose.x;
  EXPECT_TRUE(differs);
}

TEST(Scene, ARowWithItsOwnPopulationDrawsFromItAndClassesFollowTheRule) {
  Layout l = one_row(BayStyle::kPerpendicular, 12, 1.0);
  l.cars.length_min_m = 3.6;
  l.cars.length_max_m = 5.0;  // never a van
  ParkingRow vans = l.rows[0];
  vans.start = {2.0, 20.0};
  vans.pitch_m = 3.2;
  vans.cars = CarPopulation{};
  vans.cars->length_min_m = 5.3;  // vans by their population, whatever their length
  vans.cars->length_max_m = 6.5;
  vans.cars->width_min_m = 2.0;
  vans.cars->width_max_m = 2.3;
  ParkingRow mixed = vans;  // a population reaching into van lengths: classified one by one
  mixed.start = {2.0, 40.0};
  mixed.cars->length_min_m = 4.0;
  l.rows.push_back(vans);
  l.rows.push_back(mixed);
  l.vehicles.push_back({OrientedBox{Pose2(-20.0, 0.0, 0.0), 5.8, 2.1}, false});
  const Scene s = build_scene(l, 3);
  int cars = 0, vans_seen = 0, mixed_vans = 0, mixed_cars = 0;
  for (const auto& c : s.cars) {
    // Offset across the rows (heading 30 deg): 1.6 m at the first row's line, 16.3 and 33.6 m
    // at the others'; the bays reach 5-7 m beyond.
    const double across = -0.5 * c.box.pose.x + 0.5 * std::sqrt(3.0) * c.box.pose.y;
    if (c.box.pose.x < -10.0) {
      EXPECT_EQ(c.vehicle_class, VehicleClass::kVan) << "a 5.8 m fixed vehicle";
    } else if (across < 12.0) {
      ++cars;
      EXPECT_GE(c.box.length_m, 3.6);
      EXPECT_LE(c.box.length_m, 5.0);
      EXPECT_EQ(c.vehicle_class, VehicleClass::kCar);
    } else if (across < 30.0) {
      ++vans_seen;
      EXPECT_GE(c.box.length_m, 5.3);
      EXPECT_LE(c.box.length_m, 6.5);
      EXPECT_GE(c.box.width_m, 2.0);
      EXPECT_EQ(c.vehicle_class, VehicleClass::kVan);
    } else {
      const bool van = c.box.length_m >= kVanMinLength_m;
      (van ? mixed_vans : mixed_cars) += 1;
      EXPECT_EQ(c.vehicle_class, van ? VehicleClass::kVan : VehicleClass::kCar) << c.box.length_m;
    }
  }
  EXPECT_EQ(cars, 12);
  EXPECT_EQ(vans_seen, 12);
  EXPECT_GT(mixed_vans, 0);
  EXPECT_GT(mixed_cars, 0);
}

TEST(Scene, PresetCarsNeitherOverlapEachOtherNorPillars) {
  for (const auto& name : preset_names()) {
    const Layout l = preset_layout(name);
    const Scene s = build_scene(l, 1);
    // campus is not a car park: a dozen cars among its buildings (presets_campus_test.cpp).
    EXPECT_GE(s.cars.size(), name == "campus" ? 10u : 15u) << name;
    for (size_t i = 0; i < s.cars.size(); ++i) {
      for (size_t j = i + 1; j < s.cars.size(); ++j) {
        EXPECT_EQ(area(convex_intersection(s.cars[i].box.polygon(), s.cars[j].box.polygon())), 0.0)
            << name << " cars " << i << ", " << j;
      }
      for (const auto& p : l.pillars) {
        EXPECT_FALSE(s.cars[i].box.contains(p.centre)) << name;
      }
    }
  }
}

TEST(Scene, RoundedOutlineLiesOnTheBoxWithCutCorners) {
  const OrientedBox box{Pose2(1.0, -2.0, 0.7), 4.4, 1.8};
  const Polygon sharp = rounded_outline(box, 0.0);
  ASSERT_EQ(sharp.size(), 4u);
  const auto corners = box.corners();
  for (int k = 0; k < 4; ++k) EXPECT_NEAR((sharp[k] - corners[k]).norm(), 0.0, 1e-12);
  const Polygon round = rounded_outline(box, 0.3, 4);
  ASSERT_EQ(round.size(), 16u);
  EXPECT_GT(signed_area(round), 0.0);  // counter-clockwise
  for (const auto& p : round) {
    const Eigen::Vector2d l = box.pose.inverse_transform(p);
    // On the boundary: on a side line, or on a corner arc of radius 0.3.
    const double ex = 2.2 - std::abs(l.x()), ey = 0.9 - std::abs(l.y());
    EXPECT_GE(ex, -1e-12);
    EXPECT_GE(ey, -1e-12);
    const bool on_side = std::abs(ex) < 1e-9 || std::abs(ey) < 1e-9;
    const double arc = std::hypot(std::abs(l.x()) - 1.9, std::abs(l.y()) - 0.6);
    EXPECT_TRUE(on_side || std::abs(arc - 0.3) < 1e-9);
  }
  // The cut corner takes away r^2 (4 - pi) of area (less a little for the polygonal arcs).
  const double lost = box.area() - area(round);
  EXPECT_GT(lost, 0.09 * (4 - kPi));
  EXPECT_LT(lost, 0.09 * 4);
}

TEST(Scene, InFrameExpressesEverythingInTheGivenFrame) {
  Layout l = one_row(BayStyle::kPerpendicular, 3, 1.0);
  l.trees.push_back({{10.0, 10.0}, 0.3});
  l.walls.push_back({{{0, 0}, {5, 0}}});
  const Scene s = build_scene(l, 1);
  const Pose2 frame(3.0, 4.0, 0.5);
  const Scene f = in_frame(s, frame);
  ASSERT_EQ(f.cars.size(), s.cars.size());
  for (size_t i = 0; i < s.cars.size(); ++i) {
    const Pose2 back = frame * f.cars[i].box.pose;
    EXPECT_NEAR(back.x, s.cars[i].box.pose.x, 1e-9);
    EXPECT_NEAR(back.y, s.cars[i].box.pose.y, 1e-9);
    EXPECT_NEAR(axis_diff(back.theta, s.cars[i].box.pose.theta), 0.0, 1e-9);
    EXPECT_NEAR((frame.transform(f.cars[i].outline[0]) - s.cars[i].outline[0]).norm(), 0.0, 1e-9);
  }
  EXPECT_NEAR((frame.transform(f.circles[0].centre) - Eigen::Vector2d(10, 10)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((frame.transform(f.walls[0].points[1]) - Eigen::Vector2d(5, 0)).norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace parkmap
