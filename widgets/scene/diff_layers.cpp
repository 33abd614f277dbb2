#include "widgets/scene/diff_layers.h"

#include "widgets/palette.h"

namespace parkmap {

QColor change_color(Change c) {
  switch (c) {
    case Change::kLeft:
      return palette::change_left();
    case Change::kArrived:
      return palette::change_arrived();
    case Change::kMoved:
      return palette::change_moved();
    case Change::kUnobserved:
      return palette::change_unobserved();
    case Change::kUnchanged:
      return palette::change_unchanged();
  }
  return palette::change_unobserved();
}

void add_changes(PolyBuilder& out, const MapDiff& diff, double z) {
  for (const auto& c : diff.changes) {
    const OrientedBox box{c.pose, c.length_m, c.width_m};
    const QColor color = change_color(c.change);
    out.add_box(box, color, z);
    const auto k = box.corners();
    if (c.change == Change::kLeft) {
      out.add_line(k[0], k[2], color, z);
      out.add_line(k[1], k[3], color, z);
    } else if (c.change == Change::kArrived) {
      // Inset by a fifth of the width: inside the box at any size.
      const double inset = 0.2 * c.width_m;
      out.add_box(OrientedBox{c.pose, c.length_m - 2.0 * inset, c.width_m - 2.0 * inset}, color, z);
    }
  }
}

QColor bay_color(BayState s) {
  switch (s) {
    case BayState::kFree:
      return palette::bay_free();
    case BayState::kOccupied:
      return palette::bay_occupied();
    case BayState::kUnknown:
      return palette::bay_unknown();
  }
  return palette::bay_unknown();
}

void add_bays(PolyBuilder& out, const BayLayout& bays, double z) {
  for (const auto& b : bays.bays) {
    const QColor color = bay_color(b.state);
    out.add_box(b.box, color, z);
    if (b.state == BayState::kFree) {
      const auto k = b.box.corners();
      out.add_line(k[0], k[2], color, z);
    }
  }
}

}  // namespace parkmap
