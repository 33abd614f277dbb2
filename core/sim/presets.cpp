// The built-in car parks and the list of presets (campus, herringbone-vans, straight-street and
// multi-storey live in presets_*.cpp). Coordinates in metres in each layout's own frame; the
// simulator re-expresses everything in the frame of the first scan. Rows: see ParkingRow in
// layout.h.
#include "core/sim/presets.h"

#include "core/io/diagnostic.h"
#include "core/sim/preset_builders.h"

namespace parkmap {
namespace {

using namespace preset_builders;

// Small open-air lot: a double row (back to back over a kerb) in the middle, a single row
// against a fence to the north, trees and lamp posts along the southern kerb. The drive
// circles the double row: its cars are seen from the front in the aisles and from the side at
// the row ends and through empty bays. One lap: 100 m, about 45 s.
Layout surface_lot() {
  Layout l;
  l.name = "surface-lot";
  l.description =
      "small surface lot: a double row of 8+8 perpendicular bays, a row of 8 "
      "along a fence, trees and lamp posts; a loop around the double row";
  l.rows.push_back(row(BayStyle::kPerpendicular, V(0, 0), 0, 8, -1, 0.8));
  ParkingRow north = row(BayStyle::kPerpendicular, V(0, 0), 0, 8, +1, 0.8);
  north.kerb = true;
  l.rows.push_back(north);
  l.rows.push_back(row(BayStyle::kPerpendicular, V(0, 18), 0, 8, -1, 0.75));
  l.walls.push_back(line({V(-10, 18.3), V(30, 18.3)}));  // fence
  l.kerbs.push_back(line({V(-10, -13.5), V(30, -13.5)}));
  for (double x = -6; x <= 27; x += 8) l.trees.push_back({V(x, -15.0), 0.2});
  l.pillars.push_back({V(-2.0, 0.0), 0.25, true});  // lamp posts at the ends of the double row
  l.pillars.push_back({V(22.0, 0.0), 0.25, true});
  l.path = rectangle_loop(-6, -9, 26, 9, 2.5);
  return l;
}

// Underground garage: outer walls, one row along the south wall, a double row with pillars
// on its spine, one row along the north wall; the drive circles the double row. One lap:
// 116 m, about 50 s.
Layout garage() {
  Layout l;
  l.name = "garage";
  l.description =
      "multi-row garage: 4 rows of 12 perpendicular bays, pillars every 3 bays "
      "on the spine of the double row, outer walls; a loop around the double row";
  l.rows.push_back(row(BayStyle::kPerpendicular, V(0, -13.7), 0, 12, +1, 0.8));
  l.rows.push_back(row(BayStyle::kPerpendicular, V(0, 5.5), 0, 12, -1, 0.8));
  l.rows.push_back(row(BayStyle::kPerpendicular, V(0, 5.5), 0, 12, +1, 0.8));
  l.rows.push_back(row(BayStyle::kPerpendicular, V(0, 23.7), 0, 12, -1, 0.8));
  l.walls.push_back(line({V(-9, -14), V(39, -14), V(39, 24), V(-9, 24), V(-9, -14)}));
  // Spine pillars at bay boundaries every 3 bays, and beside the ends of the outer rows.
  for (double x = 0.0; x <= 30.0; x += 7.5) l.pillars.push_back({V(x, 5.5), 0.4, false});
  for (double x : {-3.0, 33.0}) {
    for (double y : {-11.0, 5.5, 21.0}) l.pillars.push_back({V(x, y), 0.5, false});
  }
  l.path = rectangle_loop(-4.5, -4.5, 34.5, 14.5, 2.5);
  return l;
}

// A city block with parallel parking on both sides of the two streets along it; building
// walls behind the pavements, street trees at the kerb. The drive goes round the block
// (right-hand traffic). One lap: 148 m, about 55 s.
Layout street() {
  Layout l;
  l.name = "street";
  l.description =
      "street with parallel parking: two streets with 6 parallel bays on each "
      "side along a building block, trees on the pavements; a loop round the block";
  // Streets 11 m kerb to kerb (a parking lane and a travel lane each way), pavements 3 m.
  for (double yc : {0.0, 24.0}) {
    ParkingRow south = row(BayStyle::kParallel, V(4, yc - 5.5), 0, 6, +1, 0.85);
    ParkingRow north = row(BayStyle::kParallel, V(4, yc + 5.5), 0, 6, -1, 0.85);
    south.kerb = north.kerb = true;
    l.rows.push_back(south);
    l.rows.push_back(north);
    for (double x = 7; x <= 37; x += 10) {
      l.trees.push_back({V(x, yc - 6.3), 0.18});
      l.trees.push_back({V(x + 5, yc + 6.3), 0.18});
    }
  }
  // Buildings: the block between the streets, and facades across each street with side
  // streets at both ends.
  l.walls.push_back(line({V(4, 8.5), V(40, 8.5), V(40, 15.5), V(4, 15.5), V(4, 8.5)}));
  for (double y : {-8.5, 32.5}) {
    l.walls.push_back(line({V(-14, y), V(-6, y)}));
    l.walls.push_back(line({V(2, y), V(42, y)}));
    l.walls.push_back(line({V(50, y), V(58, y)}));
  }
  l.path = rectangle_loop(-2, -1.75, 46, 25.75, 3.0);
  return l;
}

// Angled (60 deg) bays on both sides of two one-way aisles (herringbone), walls at both ends.
// The drive goes east along the first aisle and west along the second. One lap: 109 m, about
// 45 s.
Layout angled() {
  Layout l;
  l.name = "angled";
  l.description =
      "angled bays: 4 rows of 10 bays at 60 deg along two one-way aisles; a loop "
      "through both aisles";
  // Each car's nose points the way a driver enters the bay from the one-way aisle.
  l.rows.push_back(row(BayStyle::kAngled, V(28.87, 0), 180, 10, -1, 0.8));
  l.rows.push_back(row(BayStyle::kAngled, V(28.87, 15.5), 180, 10, +1, 0.8));
  l.rows.push_back(row(BayStyle::kAngled, V(0, 15.5), 0, 10, +1, 0.8));
  l.rows.push_back(row(BayStyle::kAngled, V(0, 31), 0, 10, -1, 0.8));
  l.walls.push_back(line({V(-10, -1), V(40, -1)}));
  l.walls.push_back(line({V(-10, 32), V(40, 32)}));
  l.kerbs.push_back(line({V(0, 15.5), V(28.87, 15.5)}));
  for (double y : {3.0, 12.0, 19.0, 28.0}) {
    l.trees.push_back({V(-9.0, y), 0.25});
    l.trees.push_back({V(39.0, y), 0.25});
  }
  l.path = rectangle_loop(-5, 7.75, 34, 23.25, 2.5);
  return l;
}

}  // namespace

std::vector<std::string> preset_names() {
  return {"surface-lot", "garage",           "street",          "angled",
          "campus",      "herringbone-vans", "straight-street", "multi-storey"};
}

Layout preset_layout(const std::string& name) {
  if (name == "surface-lot") return surface_lot();
  if (name == "garage") return garage();
  if (name == "street") return street();
  if (name == "angled") return angled();
  if (name == "campus") return campus();
  if (name == "herringbone-vans") return herringbone_vans();
  if (name == "straight-street") return straight_street();
  if (name == "multi-storey") return multi_storey();
  std::string names;
  for (const auto& n : preset_names()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("unknown preset '" + name + "' (expected one of: " + names + ")");
}

}  // namespace parkmap
