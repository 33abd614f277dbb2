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
  const auto sent = window.shown_frame();
  ASSERT_TRUE(sent);
  EXPECT_GE(test::find_in(log, sent->record->scan), 0);  // a scan the scanner sent

  QString error;
  const QString out = QString::fromStdString(test::binary_dir() + "/studio_live.png");
  EXPECT_TRUE(save_png(grab_widget(window), out, &error)) << error.toStdString();

  window.apply_layers({LayerId::kScan});
  // The frame grabbed must be the one measured: a frame still queued when the view paused may
  // be drawn in between (seen under load), so grab until the shown frame stays the same.
  std::shared_ptr<const StudioFrame> frame;
  QImage img;
  for (int attempt = 0; attempt < 20; ++attempt) {
    frame = window.shown_frame();
    img = grab_widget(*window.scene_view()).convertToFormat(QImage::Format_RGB32);
    if (frame == window.shown_frame()) break;
    test::wait_for([] { return false; }, 0.1);
  }
  ASSERT_TRUE(frame);
  ASSERT_FALSE(img.isNull());
  // Only the scan layer: something is drawn (not background) where the scan's points project,
  // whatever colour the layer uses, and not half-way between the scanner and them.
  const auto drawn_near = [&](const QPointF& px) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const QColor c =
            img.pixelColor(static_cast<int>(px.x()) + dx, static_cast<int>(px.y()) + dy);
        if (test::color_distance(c, palette::background()) > 60.0) return true;
      }
    }
    return false;
  };
  const auto on_screen = [&](const QPointF& px) {
    return px.x() >= 3 && px.y() >= 3 && px.x() <= img.width() - 4 && px.y() <= img.height() - 4;
  };
  int inside = 0, hits = 0, half_inside = 0, half_hits = 0;
  const Eigen::Vector2d centre(frame->sensor_world.x, frame->sensor_world.y);
  for (const auto& p : scan_points_world(frame->record->scan, frame->sensor_world)) {
    const QPointF px = window.scene_view()->widget_pos_of(p);
    if (on_screen(px)) {
      ++inside;
      hits += drawn_near(px) ? 1 : 0;
    }
    const QPointF hx = window.scene_view()->widget_pos_of(0.5 * (centre + p));
    if (on_screen(hx)) {
      ++half_inside;
      half_hits += drawn_near(hx) ? 1 : 0;
    }
  }
  ASSERT_GT(inside, 50);
  EXPECT_GT(static_cast<double>(hits) / inside, 0.9);
  ASSERT_GT(half_inside, 50);
  EXPECT_LT(static_cast<double>(half_hits) / half_inside, 0.3);
  ASSERT_TRUE(live.indicator());
  EXPECT_TRUE(live.indicator()->isVisible());
  EXPECT_TRUE(live.indicator()->text().startsWith("streaming"))
      << live.indicator()->text().toStdString();

  live.disconnect_scanner();
}

}  // namespace
}  // namespace parkmap::studio
