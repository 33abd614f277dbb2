#include "core/sim/preset_builders.h"

#include <cmath>

namespace parkmap::preset_builders {

ParkingRow row(BayStyle style, V start, double heading_deg, int bays, int side, double occupancy) {
  ParkingRow r = ParkingRow::of_style(style);
  r.start = start;
  r.heading_rad = deg2rad(heading_deg);
  r.bays = bays;
  r.side = side;
  r.occupancy = occupancy;
  return r;
}

Polyline line(std::initializer_list<V> pts) { return Polyline{std::vector<V>(pts)}; }

Polyline box(V centre, double length_m, double width_m, double angle_deg) {
  const double a = deg2rad(angle_deg);
  const V u = 0.5 * length_m * V(std::cos(a), std::sin(a));
  const V n = 0.5 * width_m * V(-std::sin(a), std::cos(a));
  return line({centre + u - n, centre + u + n, centre - u + n, centre - u - n, centre + u - n});
}

DrivePath rectangle_loop(double x0, double y0, double x1, double y1, double speed_mps,
                         double turn_radius_m) {
  DrivePath p;
  p.waypoints = {{V(x0, y0), speed_mps},
                 {V(x1, y0), speed_mps},
                 {V(x1, y1), speed_mps},
                 {V(x0, y1), speed_mps}};
  p.turn_radius_m = turn_radius_m;
  p.loop = true;
  return p;
}

}  // namespace parkmap::preset_builders
