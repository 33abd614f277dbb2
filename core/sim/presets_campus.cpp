// The "campus" preset: a few buildings, a hedge, street furniture and a dozen parked cars
// along the ring road round them; a test bed for telling building structure from vehicles.
// Metres, in the layout's frame: the buildings stand in a row along +x between y = 0 (their
// south faces) and y = 16 (their north faces).
#include <utility>

#include "core/sim/preset_builders.h"

namespace parkmap::preset_builders {

// Three buildings 30 m x 16 m in a row, 12 m lanes between them, a ring road round the row:
//  - A (x 0-30): L-shaped (its north-east quarter is missing), a 3 m x 2 m porch on the south
//    face, door gaps (1.2 m) in the south and west faces;
//  - B (x 42-72): an 8 m x 2 m recess in the south face with a door at its back, two doors in
//    the north face, five bike stands (0.8 m x 0.05 m) on the pavement beside the east one;
//  - C (x 84-114): a chamfered north-east corner, doors in the south and east faces, and a
//    4.5 m x 2.5 m annex (a car-sized closed box) against the east face;
//  - lanes A-B and B-C: rows of 0.2 m bollards across their mouths, a 4 m x 0.4 m planter
//    standing free in lane B-C (seen from the north road and, through the lane, from the south);
//  - north of the north road: 6 parallel bays along a kerb (x 60-96), then a 0.8 m hedge with
//    three 2 m gaps; south of the south road: a row of 8 perpendicular bays (x 4-24) at a kerb;
//  - trees outside the west and east roads.
// The drive circles the row anticlockwise on the ring road (3 m/s, 6 m corner radius), so every
// building is passed along its south and north faces and the end ones round a third: one lap
// is about 317 m, 106 s.
Layout campus() {
  Layout l;
  l.name = "campus";
  l.description =
      "campus: 3 buildings with porch, recess, annex and door gaps, a hedge with gaps, "
      "bollards, bike stands, a planter, 8 perpendicular + 6 parallel bays; a 317 m ring road";
  // Building A: L-shaped, porch on the south face; doors at x 20-21.2 (south), y 7-8.2 (west).
  l.walls.push_back(line({V(0, 7), V(0, 0), V(8, 0), V(8, -2), V(11, -2), V(11, 0), V(20, 0)}));
  l.walls.push_back(
      line({V(21.2, 0), V(30, 0), V(30, 10), V(18, 10), V(18, 16), V(0, 16), V(0, 8.2)}));
  // Building B: recess x 52-60 in the south face (door at x 55.4-56.6 at its back); doors at
  // x 48-49.2 and 64-65.2 in the north face.
  l.walls.push_back(line({V(48, 16), V(42, 16), V(42, 0), V(52, 0), V(52, 2), V(55.4, 2)}));
  l.walls.push_back(line({V(56.6, 2), V(60, 2), V(60, 0), V(72, 0), V(72, 16), V(65.2, 16)}));
  l.walls.push_back(line({V(64, 16), V(49.2, 16)}));
  // Building C: chamfered north-east corner; doors at x 92-93.2 (south), y 10.5-11.7 (east).
  l.walls.push_back(line({V(114, 11.7), V(114, 13), V(111, 16), V(84, 16), V(84, 0), V(92, 0)}));
  l.walls.push_back(line({V(93.2, 0), V(114, 0), V(114, 10.5)}));
  l.walls.push_back(box(V(115.25, 6.25), 4.5, 2.5, 90));  // annex against C's east face
  // Hedge: y 30-30.8, x -4 to 118, gaps at x 28-30, 58-60 and 88-90.
  const std::pair<double, double> hedge[] = {{-4, 28}, {30, 58}, {60, 88}, {90, 118}};
  for (const auto& [x0, x1] : hedge) l.walls.push_back(box(V(0.5 * (x0 + x1), 30.4), x1 - x0, 0.8));
  for (double x = 66.5; x <= 70.5; x += 1.0) l.walls.push_back(box(V(x, 17.0), 0.8, 0.05, 90));
  l.walls.push_back(box(V(78, 8), 4.0, 0.4));  // planter in lane B-C
  for (double x : {32.0, 34.0, 36.0, 38.0, 40.0, 74.0, 76.0, 78.0, 80.0, 82.0}) {
    l.pillars.push_back({V(x, -1.5), 0.2, true});
  }
  for (double x : {33.0, 36.0, 39.0}) l.pillars.push_back({V(x, 17.5), 0.2, true});
  for (double y : {-2.0, 8.0, 18.0}) {
    l.trees.push_back({V(-16.0, y), 0.25});
    l.trees.push_back({V(130.0, y), 0.25});
  }
  ParkingRow bays = row(BayStyle::kPerpendicular, V(4, -16), 0, 8, +1, 0.85);
  ParkingRow kerbside = row(BayStyle::kParallel, V(60, 28), 0, 6, -1, 0.85);
  bays.kerb = kerbside.kerb = true;
  l.rows.push_back(bays);
  l.rows.push_back(kerbside);
  l.path = rectangle_loop(-10, -7, 124, 22.5, 3.0, 6.0);
  return l;
}

}  // namespace parkmap::preset_builders
