// The campus preset has the structure it promises (buildings with corners, a porch, a recess
// and doors, an annex, a hedge with gaps, bollards, bike stands, a planter), a dozen parked cars
// outside the buildings, and a drive that sees the structure from several sides.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "core/sim/drive.h"
#include "core/sim/presets.h"
#include "core/sim/scene.h"
#include "core/sim/simulator.h"
#include "tests/core/sim/preset_geometry.h"

namespace parkmap {
namespace {

using test::as_rectangle;
using test::building_rings;
using test::Corner;
using test::corners_of;
using test::Ring;

std::vector<Ring> buildings_of(const std::vector<Polyline>& walls) {
  std::vector<Ring> out;
  for (const auto& r : building_rings(walls)) {
    if (area(r.polygon) > 200.0) out.push_back(r);
  }
  return out;
}

std::vector<OrientedBox> rectangles_of(const std::vector<Polyline>& walls, double min_length_m,
                                       double max_length_m, double min_width_m,
                                       double max_width_m) {
  std::vector<OrientedBox> out;
  for (const auto& w : walls) {
    const auto b = as_rectangle(w);
    if (b && b->length_m >= min_length_m && b->length_m <= max_length_m &&
        b->width_m >= min_width_m && b->width_m <= max_width_m) {
      out.push_back(*b);
    }
  }
  return out;
}

// Runs of four corners with the turn signs `signs` whose three sides have the given lengths:
// (-, +, +, -) is a protrusion (porch) on a counter-clockwise outline, (+, -, -, +) a recess.
int bumps(const std::vector<Corner>& c, const int (&signs)[4], double min_depth_m,
          double max_depth_m, double min_width_m, double max_width_m) {
  int found = 0;
  const size_t n = c.size();
  for (size_t k = 0; k < n; ++k) {
    bool match = true;
    for (int i = 0; i < 4; ++i) {
      const double t = c[(k + i) % n].turn_rad;
      match = match && std::abs(std::abs(t) - kPi / 2) < 0.1 && (t > 0) == (signs[i] > 0);
    }
    if (!match) continue;
    const double d0 = (c[(k + 1) % n].at - c[k].at).norm();
    const double w = (c[(k + 2) % n].at - c[(k + 1) % n].at).norm();
    const double d1 = (c[(k + 3) % n].at - c[(k + 2) % n].at).norm();
    if (d0 >= min_depth_m && d0 <= max_depth_m && d1 >= min_depth_m && d1 <= max_depth_m &&
        w >= min_width_m && w <= max_width_m) {
      ++found;
    }
  }
  return found;
}

double ring_distance(const Ring& r, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (size_t i = 0; i < r.polygon.size(); ++i) {
    best = std::min(best,
                    point_segment_distance(p, r.polygon[i], r.polygon[(i + 1) % r.polygon.size()]));
  }
  return best;
}

TEST(PresetCampus, HasBuildingsWithCornersAPorchARecessAndDoors) {
  const Layout l = preset_layout("campus");
  const std::vector<Ring> buildings = buildings_of(l.walls);
  ASSERT_GE(buildings.size(), 3u);
  int porches = 0, recesses = 0, doors = 0, concave = 0;
  for (const auto& b : buildings) {
    const std::vector<Corner> corners = corners_of(b.polygon);
    int right_convex = 0;
    for (const auto& c : corners) {
      right_convex += std::abs(c.turn_rad - kPi / 2) < 0.1 ? 1 : 0;
      concave += c.turn_rad < 0 ? 1 : 0;
    }
    EXPECT_GE(right_convex, 3) << "a building has real corners";
    porches += bumps(corners, {-1, +1, +1, -1}, 1.5, 2.5, 2.5, 3.5);  // ~3 m x 2 m
    recesses += bumps(corners, {+1, -1, -1, +1}, 1.0, 4.0, 2.0, 12.0);
    int own_doors = 0;
    for (double g : b.gaps_m) own_doors += g >= 1.0 && g <= 1.5 ? 1 : 0;
    EXPECT_GE(own_doors, 1) << "every building has a door";
    doors += own_doors;
  }
  EXPECT_GE(porches, 1);
  EXPECT_GE(recesses, 1);
  EXPECT_GE(doors, 5);
  EXPECT_GE(concave, 5);  // the porch's 2, the recess's 2 and the L-shaped building's inner one

  // A car-sized annex (a closed box) against a building.
  int annexes = 0;
  for (const auto& a : rectangles_of(l.walls, 4.0, 5.0, 2.0, 3.0)) {
    for (const auto& b : buildings) {
      double nearest = 1e9;
      for (const auto& p : a.corners()) nearest = std::min(nearest, ring_distance(b, p));
      annexes += nearest <= 0.5 ? 1 : 0;
    }
  }
  EXPECT_EQ(annexes, 1);

  // A hedge: >= 3 long 0.8 m thick rectangles on one line, broken by gaps of 1-4 m.
  std::vector<OrientedBox> hedge = rectangles_of(l.walls, 10.0, 1e9, 0.6, 1.0);
  ASSERT_GE(hedge.size(), 3u);
  const double axis = hedge[0].pose.theta;
  const Eigen::Vector2d u(std::cos(axis), std::sin(axis)), n(-u.y(), u.x());
  std::vector<std::pair<double, double>> spans;
  for (const auto& h : hedge) {
    EXPECT_LT(std::abs(axis_diff(h.pose.theta, axis)), 1e-9);
    EXPECT_NEAR(n.dot(h.pose.translation() - hedge[0].pose.translation()), 0.0, 1e-9);
    const double c = u.dot(h.pose.translation());
    spans.push_back({c - 0.5 * h.length_m, c + 0.5 * h.length_m});
  }
  std::sort(spans.begin(), spans.end());
  int gaps = 0;
  for (size_t i = 1; i < spans.size(); ++i) {
    const double g = spans[i].first - spans[i - 1].second;
    EXPECT_GE(g, 1.0);
    EXPECT_LE(g, 4.0);
    ++gaps;
  }
  EXPECT_GE(gaps, 2);

  int bollards = 0;
  for (const auto& p : l.pillars) bollards += p.round && p.size_m >= 0.15 && p.size_m <= 0.3;
  EXPECT_GE(bollards, 3);
  EXPECT_GE(rectangles_of(l.walls, 0.5, 1.2, 0.0, 0.1).size(), 3u);  // bike stands
  EXPECT_EQ(rectangles_of(l.walls, 3.5, 4.5, 0.3, 0.5).size(), 1u);  // the planter
}

TEST(PresetCampus, HasADozenCarsInABayRowAndAlongAKerbOutsideTheBuildings) {
  const Layout l = preset_layout("campus");
  const Drive drive(l.path);
  EXPECT_TRUE(drive.loop());
  EXPECT_GE(drive.length_m(), 300.0);
  EXPECT_LE(drive.length_m(), 600.0);
  const std::vector<Ring> buildings = buildings_of(l.walls);
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scene s = build_scene(l, seed);
    EXPECT_GE(s.cars.size(), 10u);
    EXPECT_LE(s.cars.size(), 16u);
    int across = 0, along = 0;  // the buildings' faces run along x
    for (const auto& c : s.cars) {
      across += std::abs(axis_diff(c.box.pose.theta, kPi / 2)) < deg2rad(10) ? 1 : 0;
      along += std::abs(axis_diff(c.box.pose.theta, 0.0)) < deg2rad(10) ? 1 : 0;
      for (const auto& b : buildings) {
        for (const auto& p : c.box.corners()) EXPECT_FALSE(test::polygon_contains(b.polygon, p));
      }
    }
    EXPECT_GE(across, 5) << "the perpendicular bay row";
    EXPECT_GE(along, 3) << "the parallel bays along the kerb";
    EXPECT_EQ(across + along, static_cast<int>(s.cars.size()));
  }
}

// One noiseless lap, every 3rd scan: beam endpoints on each building's outline lie on faces
// facing at least two ways; the annex is hit on two of its sides, the planter on both long
// sides.
TEST(PresetCampus, TheDriveSeesTheStructureFromSeveralSides) {
  SimOptions o;
  o.noiseless_scanner();
  o.motion_during_scan = false;
  Simulator sim(preset_layout("campus"), o, 1);
  const Scene& scene = sim.scene();  // world frame; its walls start with the layout's, in order
  const std::vector<Ring> buildings = buildings_of(scene.walls);
  ASSERT_EQ(buildings.size(), 3u);
  const auto annex = rectangles_of(scene.walls, 4.0, 5.0, 2.0, 3.0);
  const auto planter = rectangles_of(scene.walls, 3.5, 4.5, 0.3, 0.5);
  ASSERT_EQ(annex.size(), 1u);
  ASSERT_EQ(planter.size(), 1u);
  std::vector<std::map<size_t, int>> building_hits(buildings.size());
  std::map<int, int> annex_hits, planter_hits;  // per side, corners k -> k + 1
  auto side_hits = [](const OrientedBox& b, const Eigen::Vector2d& p, std::map<int, int>& hits) {
    const auto c = b.corners();
    for (int k = 0; k < 4; ++k) {
      if (point_segment_distance(p, c[k], c[(k + 1) % 4]) < 0.02) ++hits[k];
    }
  };
  for (int k = 0; auto s = sim.next(); ++k) {
    if (k % 3 != 0) continue;
    const LaserScan& scan = s->record.scan;
    const Pose2 sensor = s->truth_pose.pose * scan.sensor_in_robot;
    for (int i = 0; i < scan.size(); ++i) {
      if (!scan.is_valid(i)) continue;
      const Eigen::Vector2d p = sensor.transform(scan.point(i));
      for (size_t b = 0; b < buildings.size(); ++b) {
        const Polygon& poly = buildings[b].polygon;
        for (size_t e = 0; e < poly.size(); ++e) {
          if (point_segment_distance(p, poly[e], poly[(e + 1) % poly.size()]) < 0.02) {
            ++building_hits[b][e];
          }
        }
      }
      side_hits(annex[0], p, annex_hits);
      side_hits(planter[0], p, planter_hits);
    }
  }
  for (size_t b = 0; b < buildings.size(); ++b) {
    const Polygon& poly = buildings[b].polygon;
    double widest = 0.0;  // largest angle between the outward normals of two well-hit faces
    for (const auto& [e, n] : building_hits[b]) {
      for (const auto& [f, m] : building_hits[b]) {
        if (n < 30 || m < 30) continue;
        const Eigen::Vector2d de = poly[(e + 1) % poly.size()] - poly[e];
        const Eigen::Vector2d df = poly[(f + 1) % poly.size()] - poly[f];
        widest = std::max(
            widest, std::abs(angle_diff(std::atan2(de.y(), de.x()), std::atan2(df.y(), df.x()))));
      }
    }
    EXPECT_GT(rad2deg(widest), 179.0) << "building " << b << " seen from opposite sides";
  }
  int annex_sides = 0;
  for (const auto& [k, n] : annex_hits) annex_sides += n >= 10 ? 1 : 0;
  EXPECT_GE(annex_sides, 2);
  // Box corners start at (+L/2, -W/2), counter-clockwise: sides 1 (1 -> 2) and 3 (3 -> 0) are
  // the planter's long sides.
  EXPECT_GE(planter_hits[1], 10);
  EXPECT_GE(planter_hits[3], 10);
}

}  // namespace
}  // namespace parkmap
