#include "widgets/heat_map.h"

#include <gtest/gtest.h>

#include <array>

#include "widgets/palette.h"

namespace parkmap {
namespace {

// A 4 m x 4 m histogram at 0.1 m with one filled tile whose cell (ix, iy) = (23, 27) at theta
// slice 3 holds the maximum.
PoseHistogram small_histogram() {
  HistogramOptions o;
  o.range_m = 2.0;
  o.xy_resolution_m = 0.1;
  o.theta_resolution_rad = kPi / 10;
  PoseHistogram h(HistogramGrid::from(o));
  std::array<float, PoseHistogram::kTile * PoseHistogram::kTile> tile{};
  tile.fill(1.0f);
  tile[(27 - 24) * PoseHistogram::kTile + (23 - 16)] =
      5.0f;  // tile (tx 2, ty 3) starts at (16, 24)
  h.add_tile(3, 2, 3, tile.data());
  h.finalize();
  return h;
}

TEST(HeatMap, FilledRectIsTheFilledTileGrownByTheMargin) {
  const PoseHistogram h = small_histogram();
  const HistogramSlice s = h.max_over_theta();
  EXPECT_EQ(filled_cell_rect(s, 0), QRect(16, 24, 8, 8));
  EXPECT_EQ(filled_cell_rect(s, 2), QRect(14, 22, 12, 12));
  EXPECT_EQ(filled_cell_rect(s, 100), QRect(0, 0, 40, 40));  // clipped to the grid
}

TEST(HeatMap, CellsAreColouredByValueWithYUp) {
  const PoseHistogram h = small_histogram();
  const HistogramSlice s = h.max_over_theta();
  const QRect cells(16, 24, 8, 8);
  const QImage img = render_heat_map(s, cells);
  ASSERT_EQ(img.size(), QSize(8, 8));
  // Cell (23, 27): column 7, row = bottom (31) - 27 = 4.
  EXPECT_EQ(img.pixelColor(7, 4), palette::heat(1.0));
  EXPECT_EQ(img.pixelColor(0, 0), palette::heat(0.2));
  // A slice at another theta is empty: background everywhere.
  const QImage empty = render_heat_map(h.at_theta(h.grid().theta(5)), cells, 5.0f);
  EXPECT_EQ(empty.pixelColor(7, 4), palette::background());
  // At its own theta the cell has the maximum.
  EXPECT_EQ(render_heat_map(h.at_theta(h.grid().theta(3)), cells).pixelColor(7, 4),
            palette::heat(1.0));
}

TEST(Palette, HeatRampIsOrderedFromDarkToLight) {
  EXPECT_LT(palette::heat(0.0).lightness(), palette::heat(0.5).lightness());
  EXPECT_LT(palette::heat(0.5).lightness(), palette::heat(1.0).lightness());
  EXPECT_EQ(palette::heat(-1.0), palette::heat(0.0));
  EXPECT_EQ(palette::heat(2.0), palette::heat(1.0));
}

}  // namespace
}  // namespace parkmap
