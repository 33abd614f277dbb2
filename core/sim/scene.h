#pragma once
// The concrete world drawn from a Layout for a seed: every car with its true box and body
// outline, and every surface the laser can hit, in one frame.
#include <cstdint>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/polygon.h"
#include "core/geometry/pose2.h"
#include "core/sim/layout.h"
#include "core/sim/vehicle_class.h"

namespace parkmap {

struct SceneCar {
  OrientedBox box;  // true pose (axis in (-pi/2, pi/2]) and size: what truth.json lists
  bool dark = false;
  VehicleClass vehicle_class = VehicleClass::kCar;  // truth.json's "class" (vehicle_class.h)
  Polygon outline;  // closed body outline with rounded corners, counter-clockwise
};

struct SceneCircle {
  Eigen::Vector2d centre{0.0, 0.0};
  double radius_m = 0.0;
};

struct Scene {
  std::vector<SceneCar> cars;
  std::vector<Polyline> walls;       // walls and square pillars (closed polylines)
  std::vector<SceneCircle> circles;  // trees and round pillars
  std::vector<Polyline> kerbs;
};

// Draws car sizes, occupancy, jitter and paint from `seed` (deterministic), each row's from its
// own population when it has one (ParkingRow::cars) and the layout's otherwise; rows' cars keep
// a minimum clearance of 0.2 m from each other and from fixed vehicles. Each car's class follows
// classify_vehicle() (vehicle_class.h). Frame: the layout's.
Scene build_scene(const Layout& layout, uint64_t seed);

// Rounded-rectangle outline of a car body: the box with corners cut by arcs of radius r
// (clamped to the half width), `arc_points` points per corner. Counter-clockwise.
Polygon rounded_outline(const OrientedBox& box, double corner_radius_m, int arc_points = 4);

// The same scene seen from `frame`: every element expressed in frame's coordinates
// (frame.inverse() applied). Car axes are re-normalised to (-pi/2, pi/2].
Scene in_frame(const Scene& scene, const Pose2& frame);

}  // namespace parkmap
