// The "multi-storey" preset (issue 18, "a bigger loop"): one floor of a multi-storey car park,
// 141 m x 60.6 m inside its outer walls. Metres, in the layout's frame: the rows run along +x
// from x = 0 to x = 112.5, the floor spans y = -0.3 (south wall) to y = 60.3 (north wall).
#include "core/sim/preset_builders.h"

namespace parkmap::preset_builders {
namespace {

constexpr int kBaysPerRow = 45;                              // 2.5 m pitch: rows 112.5 m long
constexpr double kRowEnd_m = 2.5 * kBaysPerRow;              // x of the east end of every row
constexpr double kWest_m = -14.0, kEast_m = 127.0;           // x of the outer walls
constexpr double kSouth_m = -0.3, kNorth_m = 60.3;           // y of the outer walls
constexpr double kSpines_m[] = {20.0, 40.0};                 // y of the double rows' spines
constexpr double kAisles_m[] = {10.0, 30.0, 50.0};           // y of the drive in the three aisles
constexpr double kWestDrive_m = -7.0, kEastDrive_m = 120.0;  // x of the end drives

}  // namespace

// Six rows of 45 perpendicular bays (270 bays) along three aisles: a single row against the
// south wall, two double rows back to back on spines at y = 20 and y = 40 (square pillars on
// the spines every 3 bays), a single row of shorter city cars and estates against the north
// wall. At both ends of each spine a stair / lift core (a 3.5 m x 10 m walled block) stands
// between the rows and the end drive: driving along an end drive, the next aisle stays hidden
// behind it until the robot reaches the aisle's mouth (the blind corners). Ramps: a walled lane
// 3.5 m wide against the west wall (open to the south) and one against the east wall (open to
// the north), the ramp's end where it leaves the scan plane drawn as a wall across the lane.
// Pillars beside the ends of the wall rows.
//
// The drive (2.5 m/s, 4 m corner radius) closes its loop twice in one lap: from the start in
// aisle 1 (heading east) it goes east along aisle 1, north along the east end, west along
// aisle 2, south along the west end back into aisle 1 (first return to the start), east along
// aisle 1 a second time, north along the east end past aisle 2 into aisle 3, west along aisle
// 3 and south along the whole west end back to the start (second return). One lap: about
// 614 m, 246 s (18,460 scans at 75 Hz).
Layout multi_storey() {
  Layout l;
  l.name = "multi-storey";
  l.description =
      "multi-storey floor 141 x 61 m: 6 rows of 45 perpendicular bays (270) along 3 aisles, "
      "spine pillars, stair cores hiding the aisle ends, 2 ramps; a 614 m drive closing twice";
  CarPopulation city;  // the north row: city cars to estates
  city.length_min_m = 3.5;
  city.length_max_m = 5.2;
  ParkingRow south = row(BayStyle::kPerpendicular, V(0, 0), 0, kBaysPerRow, +1, 0.8);
  ParkingRow north = row(BayStyle::kPerpendicular, V(0, 60), 0, kBaysPerRow, -1, 0.8);
  north.cars = city;
  l.rows.push_back(south);
  const double spine_occupancy[2][2] = {{0.8, 0.85}, {0.75, 0.8}};
  for (int k = 0; k < 2; ++k) {
    const double y = kSpines_m[k];
    l.rows.push_back(
        row(BayStyle::kPerpendicular, V(0, y), 0, kBaysPerRow, -1, spine_occupancy[k][0]));
    l.rows.push_back(
        row(BayStyle::kPerpendicular, V(0, y), 0, kBaysPerRow, +1, spine_occupancy[k][1]));
  }
  l.rows.push_back(north);

  l.walls.push_back(line({V(kWest_m, kSouth_m), V(kEast_m, kSouth_m), V(kEast_m, kNorth_m),
                          V(kWest_m, kNorth_m), V(kWest_m, kSouth_m)}));
  // Cores at the spine ends: 1 m clear of the rows' first and last bays, >= 2 m clear of the
  // end drives (and of its corner arcs).
  for (const double y : kSpines_m) {
    l.walls.push_back(box(V(-2.75, y), 3.5, 10.0));
    l.walls.push_back(box(V(kRowEnd_m + 2.75, y), 3.5, 10.0));
  }
  // Ramps: the inner side wall and the wall across the lane at the ramp's end.
  l.walls.push_back(line({V(kWest_m, 38), V(kWest_m + 3.5, 38), V(kWest_m + 3.5, 22)}));
  l.walls.push_back(line({V(kEast_m, 22), V(kEast_m - 3.5, 22), V(kEast_m - 3.5, 38)}));

  for (const double y : kSpines_m) {
    for (double x = 0.0; x <= kRowEnd_m + 1e-9; x += 7.5)
      l.pillars.push_back({V(x, y), 0.4, false});
  }
  for (const double x : {-2.5, kRowEnd_m + 2.5}) {
    for (const double y : {3.0, 57.0}) l.pillars.push_back({V(x, y), 0.5, false});
  }

  const double speed = 2.5;
  const double a1 = kAisles_m[0], a2 = kAisles_m[1], a3 = kAisles_m[2];
  l.path.waypoints = {{V(kWestDrive_m, a1), speed}, {V(kEastDrive_m, a1), speed},
                      {V(kEastDrive_m, a2), speed}, {V(kWestDrive_m, a2), speed},
                      {V(kWestDrive_m, a1), speed}, {V(kEastDrive_m, a1), speed},
                      {V(kEastDrive_m, a3), speed}, {V(kWestDrive_m, a3), speed}};
  l.path.turn_radius_m = 4.0;
  l.path.loop = true;
  return l;
}

}  // namespace parkmap::preset_builders
