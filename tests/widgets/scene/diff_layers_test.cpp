// The reference map's layer builders (widgets/scene/diff_layers.h): each change and bay in its
// colour (left red, arrived green, moved amber, unobserved grey, unchanged faint; bays free or
// occupied), a left vehicle crossed and an arrived one with an inner box.
#include "widgets/scene/diff_layers.h"

#include <gtest/gtest.h>

#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <set>

#include "widgets/palette.h"

namespace parkmap {
namespace {

std::set<std::array<int, 4>> colors_of(vtkPolyData* poly) {
  auto* colors = vtkUnsignedCharArray::SafeDownCast(poly->GetPointData()->GetArray("colors"));
  std::set<std::array<int, 4>> out;
  for (vtkIdType i = 0; colors && i < colors->GetNumberOfTuples(); ++i) {
    out.insert({colors->GetValue(4 * i), colors->GetValue(4 * i + 1), colors->GetValue(4 * i + 2),
                colors->GetValue(4 * i + 3)});
  }
  return out;
}

std::array<int, 4> rgba(const QColor& c) { return {c.red(), c.green(), c.blue(), c.alpha()}; }

MapChange change(Change kind, double x) {
  MapChange c;
  c.change = kind;
  c.pose = Pose2(x, 0.0, 0.0);
  c.length_m = 4.5;
  c.width_m = 1.8;
  return c;
}

TEST(DiffLayers, ChangesAreDrawnInTheirColours) {
  EXPECT_EQ(change_color(Change::kLeft).red(), 225);
  EXPECT_GT(change_color(Change::kArrived).green(), change_color(Change::kArrived).red());
  EXPECT_LT(change_color(Change::kUnchanged).alpha(), 255);  // faint
  EXPECT_EQ(change_color(Change::kUnobserved), palette::change_unobserved());
  MapDiff d;
  d.changes = {change(Change::kLeft, 0), change(Change::kArrived, 10)};
  PolyBuilder b;
  add_changes(b, d, 0.1);
  // Left: its box (one closed polyline) and the cross (two lines); arrived: two boxes.
  EXPECT_EQ(b.line_count(), 3 + 2);
  EXPECT_EQ(colors_of(b.build()),
            (std::set{rgba(palette::change_left()), rgba(palette::change_arrived())}));
  PolyBuilder moved;
  d.changes = {change(Change::kMoved, 0), change(Change::kUnchanged, 5),
               change(Change::kUnobserved, 9)};
  add_changes(moved, d, 0.1);
  EXPECT_EQ(moved.line_count(), 3);  // boxes only
  EXPECT_EQ(colors_of(moved.build()),
            (std::set{rgba(palette::change_moved()), rgba(palette::change_unchanged()),
                      rgba(palette::change_unobserved())}));
}

TEST(DiffLayers, BaysAreDrawnFreeOrOccupied) {
  BayLayout layout;
  Bay free_bay, occupied;
  free_bay.box = OrientedBox{Pose2(0, 0, kPi / 2.0), 4.5, 2.5};
  free_bay.state = BayState::kFree;
  occupied.box = OrientedBox{Pose2(2.5, 0, kPi / 2.0), 4.5, 2.5};
  occupied.state = BayState::kOccupied;
  layout.bays = {free_bay, occupied};
  PolyBuilder b;
  add_bays(b, layout, 0.0);
  EXPECT_EQ(b.line_count(), 3);  // two boxes and the free bay's diagonal
  EXPECT_EQ(colors_of(b.build()),
            (std::set{rgba(palette::bay_free()), rgba(palette::bay_occupied())}));
  EXPECT_EQ(bay_color(BayState::kUnknown), palette::bay_unknown());
}

}  // namespace
}  // namespace parkmap
