#pragma once
// Internal to the preset files (presets.cpp, presets_*.cpp): small builders for layouts drawn
// by hand, and the preset layouts that live in their own files. Metres and degrees as named.
#include <initializer_list>

#include "core/sim/layout.h"

namespace parkmap::preset_builders {

using V = Eigen::Vector2d;

// A row of `bays` bays of `style` (layout.h: ParkingRow) starting at `start`, running along
// `heading_deg`, bays to `side` (+1 left, -1 right), each occupied with probability `occupancy`.
ParkingRow row(BayStyle style, V start, double heading_deg, int bays, int side, double occupancy);

// An open polyline through `pts`.
Polyline line(std::initializer_list<V> pts);

// A closed rectangle (5 points, the first repeated) centred at `centre`, `length_m` along
// `angle_deg` and `width_m` across: hedges, benches, bike stands, annexes.
Polyline box(V centre, double length_m, double width_m, double angle_deg = 0.0);

// A closed rectangular drive through the corners (x0, y0) -> (x1, y0) -> (x1, y1) -> (x0, y1),
// `speed_mps` on the straights (the arcs slow it by the lateral acceleration limit), corners
// rounded with `turn_radius_m`.
DrivePath rectangle_loop(double x0, double y0, double x1, double y1, double speed_mps,
                         double turn_radius_m = 4.0);

// The presets defined in their own files.
Layout campus();            // presets_campus.cpp
Layout herringbone_vans();  // presets_herringbone_vans.cpp
Layout multi_storey();      // presets_multi_storey.cpp
Layout straight_street();   // presets_straight_street.cpp

}  // namespace parkmap::preset_builders
