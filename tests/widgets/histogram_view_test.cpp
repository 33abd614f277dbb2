// The histogram heat map widget shows the filled cells and marks the peaks where they are.
#include "widgets/histogram_view.h"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <array>

#include "tests/widgets/gui_test_env.h"
#include "widgets/histogram_volume_view.h"
#include "widgets/palette.h"

namespace parkmap {
namespace {

std::shared_ptr<const PoseHistogram> one_tile_histogram(double& peak_x, double& peak_y) {
  HistogramOptions o;
  o.range_m = 4.0;
  o.xy_resolution_m = 0.1;
  o.theta_resolution_rad = kPi / 10;
  auto h = std::make_shared<PoseHistogram>(HistogramGrid::from(o));
  std::array<float, PoseHistogram::kTile * PoseHistogram::kTile> tile{};
  for (size_t i = 0; i < tile.size(); ++i) tile[i] = 1.0f + static_cast<float>(i % 8);
  h->add_tile(2, 6, 5, tile.data());  // cells ix 48..55, iy 40..47
  h->finalize();
  peak_x = h->grid().x(55);
  peak_y = h->grid().y(44);
  return h;
}

TEST(HistogramView, ShowsTheHeatMapAndMarksPeaks) {
  PARKMAP_REQUIRE_DISPLAY();
  HistogramView view;
  view.resize(500, 400);
  view.show();
  double px = 0, py = 0;
  auto h = one_tile_histogram(px, py);
  view.set_histogram(h, {PeakMarker{{px, py}, true}});
  for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
  const QImage heat = view.heat_image();
  ASSERT_FALSE(heat.isNull());
  EXPECT_GT(test::count_color(heat, palette::heat(1.0), 1.0), 0);
  const QImage img = view.grab().toImage();
  const auto at = view.widget_pos_of({px, py});
  ASSERT_TRUE(at.has_value());
  // The accepted-peak circle (radius 6 px) around the peak.
  EXPECT_GT(test::count_color_near(img, *at, 8, palette::accepted_box(), 50.0), 8);
  // A slice at a theta with no filled cells is empty.
  view.set_theta(h->grid().theta(7));
  EXPECT_EQ(test::count_color(view.heat_image(), palette::background(), 1.0),
            view.heat_image().width() * view.heat_image().height());
}

TEST(HistogramVolume, PointsAboveTheThresholdOnly) {
  double px = 0, py = 0;
  auto h = one_tile_histogram(px, py);
  PolyBuilder b;
  // Values 1..8 per column, max 8: >= 0.5 * 8 keeps values 4..8, 5 of every 8 cells.
  EXPECT_EQ(add_histogram_volume(b, *h, 0.5), 5 * 8);
}

}  // namespace
}  // namespace parkmap
