// The statistics plots: the y scale follows the samples but is not flattened by a few outliers,
// and an empty plot says why instead of drawing nothing.
#include "widgets/time_plot.h"

#include <gtest/gtest.h>

#include <QImage>

#include "tests/widgets/gui_test_env.h"
#include "widgets/palette.h"

namespace parkmap {
namespace {

TEST(TimePlot, ScaleTopIgnoresAFewOutliers) {
  EXPECT_EQ(TimePlot::top_of({}), 0.0);
  EXPECT_NEAR(TimePlot::top_of({1.0, 2.0, 3.0}), 3.3, 1e-12);  // no outlier: 1.1 x max
  std::vector<double> ys(1000, 0.2);
  ys[0] = 60.0;  // the first scan's warm-up
  // The 99th percentile is 0.2: the top is 1.1 x 0.4, the outlier is clipped.
  EXPECT_NEAR(TimePlot::top_of(ys), 0.44, 1e-12);
  // Mostly zero (the map stage runs every few scans): the scale falls back to the maximum.
  std::vector<double> sparse(1000, 0.0);
  sparse[10] = 5.0;
  EXPECT_NEAR(TimePlot::top_of(sparse), 5.5, 1e-12);
}

TEST(TimePlot, EmptyPlotShowsItsText) {
  PARKMAP_REQUIRE_DISPLAY();
  TimePlot plot("Neff");
  plot.add_series("Neff", palette::particles());
  plot.resize(300, 100);
  plot.set_empty_text("no samples up to this scan");
  auto dark_pixels = [&] {
    const QImage img = plot.grab().toImage();
    int n = 0;
    // The plot area's centre, where the text goes (the legend is at the top).
    for (int y = 40; y < 70; ++y) {
      for (int x = 60; x < 240; ++x) n += qGray(img.pixel(x, y)) < 180 ? 1 : 0;
    }
    return n;
  };
  EXPECT_GT(dark_pixels(), 30);
  plot.add_sample(0, 0.0, 50.0);
  plot.add_sample(0, 1.0, 50.0);  // two samples: a line near the top (y 24), no text
  EXPECT_EQ(plot.sample_count(0), 2);
  EXPECT_LT(dark_pixels(), 30);
}

}  // namespace
}  // namespace parkmap
