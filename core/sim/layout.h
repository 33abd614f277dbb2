#pragma once
// A car park layout: parking rows of bays, explicit vehicles, walls, pillars, trees, kerbs and
// the driving path, in the layout's own frame (metres, radians). A Layout is a description;
// build_scene() (scene.h) draws the concrete cars from it for a seed.
//
// JSON schema ("parkmap.layout/1"; every key optional unless marked; degrees in JSON):
//   { "format": "parkmap.layout/1", "name": "...", "description": "...",
//     "cars": {"length_m": [3.8, 5.2], "width_m": [1.6, 2.0], "corner_radius_m": 0.25,
//              "position_jitter_m": 0.1, "angle_jitter_deg": 2, "dark_fraction": 0.15},
//     "rows": [{"start": [x, y] (required), "heading_deg": 0, "bays": N (required),
//               "style": "perpendicular" | "angled" | "parallel", "angle_deg": 60,
//               "pitch_m": 2.5, "side": "left" | "right", "occupancy": 0.8,
//               "back_gap_m": 0.3, "kerb": false,
//               "cars": {...}}],  (this row's population, the same keys as the layout's
//                                   "cars"; keys it leaves out, or the whole object, take the
//                                   layout's values)
//     "vehicles": [{"x_m", "y_m" (required), "theta_deg": 0, "length_m": 4.5,
//                   "width_m": 1.8, "dark": false}],
//     "walls": [{"points": [[x, y], [x, y], ...]}]        (a polyline, >= 2 points),
//     "pillars": [{"at": [x, y], "size_m": 0.6, "shape": "square" | "round"}],
//     "trees": [{"at": [x, y], "radius_m": 0.25}],
//     "kerbs": [{"points": [[x, y], ...]}],
//     "path": {"waypoints": [{"at": [x, y], "speed_mps": 2.0}, ...] (required, >= 2),
//              "turn_radius_m": 4.0, "max_lateral_accel_mps2": 1.5, "loop": false} }
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/angle.h"
#include "core/geometry/oriented_box.h"

namespace parkmap {

inline constexpr const char* kLayoutFormat = "parkmap.layout/1";

// How the cars of a row vary (issue 2: length 3.8-5.2 m, width 1.6-2.0 m).
struct CarPopulation {
  double length_min_m = 3.8, length_max_m = 5.2;
  double width_min_m = 1.6, width_max_m = 2.0;
  double corner_radius_m = 0.25;   // slightly rounded corners of the body outline
  double position_jitter_m = 0.1;  // std of the offset from the bay centre (along and across)
  double angle_jitter_rad = deg2rad(2.0);  // std of the axis offset from the bay direction
  double dark_fraction = 0.15;             // fraction of cars with dark paint (dropouts)
};

enum class BayStyle { kPerpendicular, kAngled, kParallel };

// A straight row of bays. The row's reference line starts at `start` and runs along
// `heading_rad`; it is the back edge of the bays (kerb, wall or the neighbouring row), and the
// bays extend from it to `side` (+1 left of the heading, -1 right). Cars stand with their axis at
// `car_angle_rad` to the row direction (90 deg perpendicular, e.g. 60 deg angled, 0 parallel),
// one every `pitch_m` along the line, their nearest corner `back_gap_m` from the line.
struct ParkingRow {
  Eigen::Vector2d start{0.0, 0.0};
  double heading_rad = 0.0;
  int bays = 1;
  BayStyle style = BayStyle::kPerpendicular;
  double car_angle_rad = kPi / 2.0;
  double pitch_m = 2.5;
  int side = +1;
  double occupancy = 0.8;  // probability that a bay holds a car
  double back_gap_m = 0.3;
  bool kerb = false;  // a kerb along the reference line
  // The population this row's cars are drawn from; unset: the layout's (Layout::cars).
  std::optional<CarPopulation> cars;

  // Defaults of car_angle_rad and pitch_m for a style (angled: 60 deg, pitch 2.5 / sin 60).
  static ParkingRow of_style(BayStyle style);
  double length_m() const { return pitch_m * bays; }
};

struct FixedVehicle {  // a car placed exactly (tests, hand-made layouts)
  OrientedBox box;
  bool dark = false;
};

struct Polyline {
  std::vector<Eigen::Vector2d> points;
};

struct Pillar {
  Eigen::Vector2d centre{0.0, 0.0};
  double size_m = 0.6;  // side of a square pillar, diameter of a round one
  bool round = false;
};

struct Tree {
  Eigen::Vector2d centre{0.0, 0.0};
  double radius_m = 0.25;  // trunk radius at scan height
};

struct Waypoint {
  Eigen::Vector2d position{0.0, 0.0};
  double speed_mps = 2.0;  // speed when passing this waypoint (linear in between), > 0
};

// The drive: a polyline of waypoints whose corners are rounded with arcs of turn_radius_m
// (smaller where segments are short), speed limited in arcs by max_lateral_accel_mps2. A loop
// returns to the first waypoint and can be driven repeatedly; an open path ends there.
struct DrivePath {
  std::vector<Waypoint> waypoints;
  double turn_radius_m = 4.0;
  double max_lateral_accel_mps2 = 1.5;
  bool loop = false;
};

struct Layout {
  std::string name;
  std::string description;
  CarPopulation cars;
  std::vector<ParkingRow> rows;
  std::vector<FixedVehicle> vehicles;
  std::vector<Polyline> walls;
  std::vector<Pillar> pillars;
  std::vector<Tree> trees;
  std::vector<Polyline> kerbs;
  DrivePath path;
};

// Parses a layout; `what` names the source in errors. Throws InputError naming the key
// ("lot.json: rows[2].bays: expected an integer >= 1, got -3") on any problem, unknown keys
// included.
Layout layout_from_json(const nlohmann::json& j, const std::string& what);
nlohmann::json layout_to_json(const Layout& layout);

// Throws IoError when unreadable, InputError (file name, byte offset or key) when malformed.
Layout load_layout_file(const std::string& path);
void save_layout_file(const std::string& path, const Layout& layout);  // atomic

}  // namespace parkmap
