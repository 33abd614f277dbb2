// The "herringbone-vans" preset: 45-degree bays along two one-way aisles, a row of vans and a
// row of cars on each aisle. Metres, in the layout's frame.
#include <cmath>

#include "core/sim/preset_builders.h"

namespace parkmap::preset_builders {
namespace {

// Vans and SUVs: 5.3-6.5 m x 2.0-2.3 m (every one of them is a "van" in truth.json).
CarPopulation vans() {
  CarPopulation p;
  p.length_min_m = 5.3;
  p.length_max_m = 6.5;
  p.width_min_m = 2.0;
  p.width_max_m = 2.3;
  p.corner_radius_m = 0.2;
  return p;
}

// A 45-degree row whose bays are `bay_width_m` wide (across the cars' axes).
ParkingRow herringbone_row(V start, double heading_deg, int bays, int side, double bay_width_m) {
  ParkingRow r = row(BayStyle::kAngled, start, heading_deg, bays, side, 0.85);
  r.car_angle_rad = deg2rad(45.0);
  r.pitch_m = bay_width_m / std::sin(r.car_angle_rad);
  return r;
}

}  // namespace

// Two one-way aisles, driven east (y = 9) and west (y = 26). Along each aisle a row of 8 van
// bays (3.1 m wide, for 2.3 m vans whose depths differ by up to 1.2 m) faces a row of 10 car
// bays (2.5 m wide); rows 2 and 3 stand back to back along y = 17. Cars lean the way a driver
// enters from the one-way aisle. Walls at both long sides, trees at the ends. One lap: about
// 118 m, 50 s.
Layout herringbone_vans() {
  Layout l;
  l.name = "herringbone-vans";
  l.description =
      "herringbone: 45 deg bays along two one-way aisles, 2 rows of 8 van/SUV bays (5.3-6.5 m) "
      "facing 2 rows of 10 car bays (3.5-5.2 m); a loop through both aisles";
  l.cars.length_min_m = 3.5;
  l.cars.length_max_m = 5.2;
  const double van_bay_m = 3.1, car_bay_m = 2.5;
  const double row_end_x = 35.4;  // the rows run from x = 0 (about) to here
  ParkingRow r1 = herringbone_row(V(row_end_x, 0), 180, 8, -1, van_bay_m);
  r1.cars = vans();
  ParkingRow r2 = herringbone_row(V(row_end_x, 17), 180, 10, +1, car_bay_m);
  ParkingRow r3 = herringbone_row(V(0, 17), 0, 8, +1, van_bay_m);
  r3.cars = vans();
  ParkingRow r4 = herringbone_row(V(0, 34), 0, 10, -1, car_bay_m);
  for (const auto& r : {r1, r2, r3, r4}) l.rows.push_back(r);
  l.walls.push_back(line({V(-12, -1), V(47, -1)}));
  l.walls.push_back(line({V(-12, 35), V(47, 35)}));
  l.kerbs.push_back(line({V(0, 17), V(row_end_x, 17)}));
  for (double y : {4.0, 13.0, 21.0, 30.0}) {
    l.trees.push_back({V(-10.0, y), 0.25});
    l.trees.push_back({V(45.0, y), 0.25});
  }
  l.path = rectangle_loop(-5, 9, 40, 26, 2.5);
  return l;
}

}  // namespace parkmap::preset_builders
