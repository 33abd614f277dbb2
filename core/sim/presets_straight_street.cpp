// The "straight-street" preset: one pass down a straight city street, no loop. Metres, in the
// layout's frame: the street runs along +x, its centre line is y = 0.
#include <utility>

#include "core/sim/preset_builders.h"

namespace parkmap::preset_builders {
namespace {

constexpr double kKerb_m = 5.5;     // |y| of the kerbs: a parking lane and a travel lane each way
constexpr double kFacade_m = 8.5;   // |y| of the building fronts: 3 m pavements
constexpr double kBack_m = 20.0;    // |y| the side walls of the buildings reach back to
constexpr double kRecess_m = 0.6;   // depth of a door recess
constexpr double kDoor_m = 1.6;     // width of a door recess
constexpr double kDoorEvery_m = 9;  // spacing of the doors along a facade

// One building's outline towards the street: a side wall from the back to the facade, the facade
// from x0 to x1 with a door recess every kDoorEvery_m, and the other side wall back. `s` is +1
// for the north side of the street, -1 for the south.
Polyline building_front(double x0, double x1, double s) {
  Polyline p;
  p.points.push_back(V(x0, s * kBack_m));
  p.points.push_back(V(x0, s * kFacade_m));
  for (double d = x0 + 0.5 * kDoorEvery_m; d + 0.5 * kDoor_m + 2.0 < x1; d += kDoorEvery_m) {
    const double a = d - 0.5 * kDoor_m, b = d + 0.5 * kDoor_m;
    p.points.push_back(V(a, s * kFacade_m));
    p.points.push_back(V(a, s * (kFacade_m + kRecess_m)));
    p.points.push_back(V(b, s * (kFacade_m + kRecess_m)));
    p.points.push_back(V(b, s * kFacade_m));
  }
  p.points.push_back(V(x1, s * kFacade_m));
  p.points.push_back(V(x1, s * kBack_m));
  return p;
}

}  // namespace

// A 150 m straight street: terraces of buildings on both sides with door recesses and 4-5 m
// alleys between them, parallel parking along both kerbs (24 bays a side, each occupied with
// probability 0.7: about 2/3 of them), a few street trees on the pavements. The robot drives once
// from x = 0 to x = 150 in the eastbound lane (1 m right of the centre line, 2.3 m from the
// southern parked cars): about 52 s.
Layout straight_street() {
  Layout l;
  l.name = "straight-street";
  l.description =
      "straight street, no loop: 150 m between facades with door recesses and alleys, 24+24 "
      "parallel bays about 2/3 occupied, a few trees; driven once end to end";
  ParkingRow south = row(BayStyle::kParallel, V(3, -kKerb_m), 0, 24, +1, 0.7);
  ParkingRow north = row(BayStyle::kParallel, V(3, kKerb_m), 0, 24, -1, 0.7);
  south.kerb = north.kerb = true;
  l.rows.push_back(south);
  l.rows.push_back(north);
  // Building spans along x (the gaps between them are alleys), different on the two sides.
  const std::pair<double, double> south_spans[] = {
      {-12, 22}, {26, 61}, {65, 98}, {103, 130}, {134, 162}};
  const std::pair<double, double> north_spans[] = {
      {-12, 15}, {19, 52}, {57, 88}, {92, 121}, {126, 162}};
  for (const auto& [x0, x1] : south_spans) l.walls.push_back(building_front(x0, x1, -1.0));
  for (const auto& [x0, x1] : north_spans) l.walls.push_back(building_front(x0, x1, +1.0));
  for (double x : {31.0, 79.0, 125.0}) l.trees.push_back({V(x, -6.6), 0.2});
  for (double x : {45.0, 101.0}) l.trees.push_back({V(x, 6.6), 0.2});
  l.path.waypoints = {{V(0, -1), 3.0}, {V(150, -1), 3.0}};
  l.path.loop = false;
  return l;
}

}  // namespace parkmap::preset_builders
