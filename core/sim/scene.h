#pragma once
// The concrete world drawn from a Layout for a seed: every car with its true box and body
// outline, and every surface the laser can hit, in one frame.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/polygon.h"
#include "core/geometry/pose2.h"
#include "core/sim/layout.h"
#include "core/sim/sim_random.h"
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

// A parking bay of a layout row: its nominal box and the car parked in it.
struct SceneBay {
  // Centre where a car of the row population's mean size stands without jitter, axis the row's
  // car axis; length the population's longest car and width the spacing across the axis
  // (pitch * sin(angle)); a parallel bay: a pitch long and as wide as the widest car.
  OrientedBox box;
  int row = 0;    // index in Layout::rows
  int index = 0;  // bay index within the row, from the row's start
  int car = -1;   // index in Scene::cars of the car parked here, -1: empty
};

struct Scene {
  std::vector<SceneCar> cars;
  std::vector<SceneBay> bays;        // every bay of every row, row by row, in bay order
  std::vector<Polyline> walls;       // walls and square pillars (closed polylines)
  std::vector<SceneCircle> circles;  // trees and round pillars
  std::vector<Polyline> kerbs;
};

// Draws car sizes, occupancy, jitter and paint from `seed` (deterministic), each row's from its
// own population when it has one (ParkingRow::cars) and the layout's otherwise; rows' cars keep
// a minimum clearance of 0.2 m from each other and from fixed vehicles. Each car's class follows
// classify_vehicle() (vehicle_class.h). Frame: the layout's.
Scene build_scene(const Layout& layout, uint64_t seed);

// The population row r's cars are drawn from (its own or the layout's).
const CarPopulation& row_population(const Layout& layout, int r);
// SceneBay::box of bay i of row r, layout frame; depends on the layout alone (not a seed).
OrientedBox bay_box(const Layout& layout, int r, int i);
// Pillars and trees as the boxes parked cars keep clear of.
std::vector<OrientedBox> obstacle_boxes(const Layout& layout);
// A new car in bay i of row r drawn from `rng` (size, paint, jitter as build_scene draws them)
// and placed as build_scene places it, clear of `cars` and of the layout's obstacles; nullopt
// when it does not fit. Layout frame.
std::optional<SceneCar> park_in_bay(const Layout& layout, int r, int i, SimRandom& rng,
                                    const std::vector<SceneCar>& cars);

// Rounded-rectangle outline of a car body: the box with corners cut by arcs of radius r
// (clamped to the half width), `arc_points` points per corner. Counter-clockwise.
Polygon rounded_outline(const OrientedBox& box, double corner_radius_m, int arc_points = 4);

// The same scene seen from `frame`: every element expressed in frame's coordinates
// (frame.inverse() applied). Car axes are re-normalised to (-pi/2, pi/2].
Scene in_frame(const Scene& scene, const Pose2& frame);

}  // namespace parkmap
