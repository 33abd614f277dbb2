// The real studio window under Xvfb, connected live to the simulated scanner through the
// serial session: the streamed scan is drawn where its points project, the live indicator
// says "streaming", and a screenshot of the window is written next to the build.
#include <gtest/gtest.h>

#include <QStatusBar>

#include "app/studio/live_indicator.h"
#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/serial_live_session.h"
#include "app/studio/serial_live_source.h"
#include "tests/app/serial/serial_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/palette.h"
#include "widgets/scene/scan_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {
namespace {

TEST(StudioLive, WindowShowsTheLiveScanFromTheSimulatedScanner) {
  PARKMAP_REQUIRE_DISPLAY();
  test::TempDir tmp;
  const lms::LmsVariant v{180, 100};
  const auto log = test::write_grid_log(tmp.path("grid.log"), v, 10);
  lms_sim::LmsSimOptions so;
  so.variant = v;
  test::SimThread sim(log, so);

  MainWindow window(/*persist_settings=*/false);
  window.resize(1200, 800);
  window.show();
  SerialLiveSession live(&window, window.worker(), nullptr, window.statusBar());
  SerialSettings s;
  s.port = QString::fromStdString(sim.port());
  s.baud = 500000;
  s.variant = v;
  live.connect_to(s);
  ASSERT_TRUE(test::wait_for(
      [&] {
        const auto f = window.shown_frame();
        return f && f->scan_count >= 15;
      },
      20.0));
  // Pause the live view so the frame on screen stays put while we look at it.
  window.pause();
  test::wait_for([] { return false; }, 0.3);
  window.redraw_if_newer();
  const auto frame = window.shown_frame();
  ASSERT_TRUE(frame);
  EXPECT_GE(test::find_in(log, frame->record->scan), 0);  // a scan the scanner sent

  const QImage img = grab_widget(*window.scene_view()).convertToFormat(QImage::Format_RGB32);
  ASSERT_FALSE(img.isNull());
  int inside = 0, hits = 0;
  for (const auto& p : scan_points_world(frame->record->scan, frame->sensor_world)) {
    const QPointF px = window.scene_view()->widget_pos_of(p);
    if (px.x() < 3 || px.y() < 3 || px.x() > img.width() - 4 || px.y() > img.height() - 4) continue;
    ++inside;
    if (test::count_color_near(img, px, 1, palette::scan_points(), 60.0) > 0) ++hits;
  }
  ASSERT_GT(inside, 50);
  EXPECT_GT(static_cast<double>(hits) / inside, 0.9);
  ASSERT_TRUE(live.indicator());
  EXPECT_TRUE(live.indicator()->isVisible());
  EXPECT_TRUE(live.indicator()->text().startsWith("streaming"))
      << live.indicator()->text().toStdString();

  QString error;
  const QString out = QString::fromStdString(test::binary_dir() + "/studio_live.png");
  EXPECT_TRUE(save_png(grab_widget(window), out, &error)) << error.toStdString();
  live.disconnect_scanner();
}

}  // namespace
}  // namespace parkmap::studio
