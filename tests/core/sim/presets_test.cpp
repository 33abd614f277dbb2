// Every preset's scene is physically possible (no car in another car or in structure, a drive
// that keeps clear of everything), and herringbone-vans and straight-street are what their
// descriptions say. Campus's structure: presets_campus_test.cpp.
#include "core/sim/presets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/io/diagnostic.h"
#include "core/sim/drive.h"
#include "core/sim/scene.h"
#include "core/sim/vehicle_class.h"
#include "tests/core/sim/preset_geometry.h"

namespace parkmap {
namespace {

using test::box_structure_distance;
using test::point_obstacle_distance;
using test::polygon_distance;

TEST(Presets, NamesAreListedInOrderAndEachBuildsItsLayout) {
  const std::vector<std::string> expected = {"surface-lot",     "garage",      "street",
                                             "angled",          "campus",      "herringbone-vans",
                                             "straight-street", "multi-storey"};
  EXPECT_EQ(preset_names(), expected);
  for (const auto& name : preset_names()) {
    const Layout l = preset_layout(name);
    EXPECT_EQ(l.name, name);
    EXPECT_FALSE(l.description.empty()) << name;
    EXPECT_EQ(l.description.find('\n'), std::string::npos) << name << ": one line";
  }
  try {
    preset_layout("parking-deck");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("straight-street, multi-storey)"), std::string::npos)
        << e.what();
  }
}

// Seeds 1-3 of every preset: cars keep the scene's 0.1 m a side from each other (scene.cpp grows
// each box by 0.2 m in length and width) and stay off walls, pillars and trees; the drive keeps
// >= 1 m from every car, wall, pillar, tree and kerb (sampled every 5 cm).
TEST(Presets, CarsStayClearOfEachOtherAndOfStructureAndTheDriveOfEverything) {
  for (const auto& name : preset_names()) {
    const Layout l = preset_layout(name);
    const Drive drive(l.path);
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(name + " seed " + std::to_string(seed));
      const Scene s = build_scene(l, seed);
      ASSERT_FALSE(s.cars.empty());
      for (size_t i = 0; i < s.cars.size(); ++i) {
        const Polygon pi = s.cars[i].box.polygon();
        for (size_t j = i + 1; j < s.cars.size(); ++j) {
          EXPECT_GE(polygon_distance(pi, s.cars[j].box.polygon()), 0.1 - 1e-9)
              << "cars " << i << ", " << j;
        }
        EXPECT_GT(box_structure_distance(s.cars[i].box, s), 0.0) << "car " << i;
      }
      double nearest = 1e9, at_s = 0.0;
      for (double d = 0.0; d <= drive.length_m(); d += 0.05) {
        const double clear = point_obstacle_distance(drive.pose_at_distance(d).translation(), s);
        if (clear < nearest) {
          nearest = clear;
          at_s = d;
        }
      }
      EXPECT_GE(nearest, 1.0) << "at s = " << at_s << " m";
    }
  }
}

// Vans (class "van": drawn from the 5.3-6.5 m population) and cars in the sizes the preset
// gives, all at 45 degrees to the rows, at least 30 % vans.
TEST(Presets, HerringboneVansMixesVansAndCarsAt45Degrees) {
  const Layout l = preset_layout("herringbone-vans");
  for (const auto& r : l.rows) {
    EXPECT_EQ(r.style, BayStyle::kAngled);
    EXPECT_NEAR(rad2deg(r.car_angle_rad), 45.0, 1e-9);
  }
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = build_scene(l, seed);
    int vans = 0;
    for (const auto& c : s.cars) {
      const double len = c.box.length_m, wid = c.box.width_m;
      if (c.vehicle_class == VehicleClass::kVan) {
        ++vans;
        EXPECT_GE(len, 5.3);
        EXPECT_LE(len, 6.5);
        EXPECT_GE(wid, 2.0);
        EXPECT_LE(wid, 2.3);
      } else {
        EXPECT_GE(len, 3.5);
        EXPECT_LE(len, 5.2);
        EXPECT_GE(wid, 1.6);
        EXPECT_LE(wid, 2.0);
      }
      // Rows run along x: every axis is 45 deg off it (either lean), up to the 2 deg jitter.
      const double off = std::abs(rad2deg(axis_diff(c.box.pose.theta, 0.0)));
      EXPECT_NEAR(off, 45.0, 8.0) << len;
    }
    EXPECT_GE(s.cars.size(), 25u);
    EXPECT_GE(vans, 0.3 * static_cast<double>(s.cars.size())) << vans << " of " << s.cars.size();
    EXPECT_LE(vans, 0.7 * static_cast<double>(s.cars.size())) << "a mixed fleet";
  }
}

TEST(Presets, StraightStreetIsOneStraightPassAlongParkedCarsAndFacades) {
  const Layout l = preset_layout("straight-street");
  const Drive drive(l.path);
  EXPECT_FALSE(drive.loop());
  EXPECT_GE(drive.length_m(), 140.0);
  EXPECT_LE(drive.length_m(), 160.0);
  const Pose2 start = drive.pose_at_distance(0.0), end = drive.pose_at_distance(drive.length_m());
  double max_turn = 0.0;
  for (double d = 0.0; d <= drive.length_m(); d += 0.5) {
    max_turn =
        std::max(max_turn, std::abs(angle_diff(drive.pose_at_distance(d).theta, start.theta)));
  }
  EXPECT_LT(rad2deg(max_turn), 5.0);
  EXPECT_NEAR((end.translation() - start.translation()).norm(), drive.length_m(), 0.5);
  // The run ends: the robot stands at the end of the street afterwards.
  const double t_end = drive.lap_duration_s();
  EXPECT_NEAR((drive.pose_at_time(t_end + 10.0).translation() - end.translation()).norm(), 0.0,
              1e-9);

  // Facades on both sides of the path (the street runs along x at y = -1).
  int north = 0, south = 0;
  for (const auto& w : l.walls) {
    bool all_north = true, all_south = true;
    for (const auto& p : w.points) {
      all_north = all_north && p.y() > 5.0;
      all_south = all_south && p.y() < -5.0;
    }
    north += all_north ? 1 : 0;
    south += all_south ? 1 : 0;
  }
  EXPECT_GE(north, 4);  // buildings, with alleys between them
  EXPECT_GE(south, 4);
  EXPECT_GE(l.trees.size(), 3u);

  int bays = 0;
  for (const auto& r : l.rows) {
    EXPECT_EQ(r.style, BayStyle::kParallel);
    bays += r.bays;
  }
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const Scene s = build_scene(l, seed);
    const double occupied = static_cast<double>(s.cars.size()) / bays;
    EXPECT_GE(occupied, 0.5) << "seed " << seed;
    EXPECT_LE(occupied, 0.8) << "seed " << seed;
    int left = 0, right = 0;
    for (const auto& c : s.cars) {
      EXPECT_LT(std::abs(rad2deg(axis_diff(c.box.pose.theta, 0.0))), 8.0);
      (c.box.pose.y > -1.0 ? left : right) += 1;
    }
    EXPECT_GE(left, 8) << "seed " << seed;
    EXPECT_GE(right, 8) << "seed " << seed;
  }
}

}  // namespace
}  // namespace parkmap
