// The real studio window under Xvfb: the scan on screen is where the log says, layers toggle,
// playback reaches the end, and a screenshot file decodes to the same content.
#include "app/studio/main_window.h"

#include <gtest/gtest.h>

#include <QImage>
#include <QOpenGLWidget>
#include <optional>

#include "app/studio/screenshot.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/palette.h"
#include "widgets/playback_bar.h"
#include "widgets/scene/scan_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {
namespace {

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    PARKMAP_REQUIRE_DISPLAY();
    log_ = test::temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
           "/room.log";
    test::write_room_log(log_, 40);
    window_ = std::make_unique<MainWindow>(/*persist_settings=*/false);
    window_->resize(1000, 700);
    window_->show();
    window_->open_log(QString::fromStdString(log_));
    QString error;
    ASSERT_TRUE(wait_for_frame(*window_, 0, 20000, &error)) << error.toStdString();
  }
  std::string log_;
  std::unique_ptr<MainWindow> window_;
};

// Fraction of the frame's scan points drawn at their projected pixel (plus `offset`) in their
// colour: their cluster's colour, or `color` if given.
double scan_points_on_screen(MainWindow& w, const QImage& img, std::optional<QColor> color = {},
                             QPointF offset = {}) {
  // Only points inside the scene widget (in `img` coordinates) count.
  const QRectF clip =
      QRectF(offset, QSizeF(w.scene_view()->size())).intersected(QRectF(img.rect()));
  const auto frame = w.shown_frame();
  const LaserScan& scan = frame->record->scan;
  int hits = 0, inside = 0;
  for (int i = 0; i < scan.size(); ++i) {
    if (!scan.is_valid(i)) continue;
    const QPointF px =
        w.scene_view()->widget_pos_of(frame->sensor_world.transform(scan.point(i))) + offset;
    if (!clip.adjusted(3, 3, -4, -4).contains(px)) continue;
    ++inside;
    const QColor expected =
        color ? *color : palette::cluster(frame->detection->beam_cluster[static_cast<size_t>(i)]);
    if (test::count_color_near(img, px, 1, expected, 60.0) > 0) ++hits;
  }
  return inside > 0 ? static_cast<double>(hits) / inside : 0.0;
}

TEST_F(MainWindowTest, ShowsTheScanWhereItsPointsProject) {
  window_->seek(12);
  QString error;
  ASSERT_TRUE(wait_for_frame(*window_, 12, 20000, &error)) << error.toStdString();
  const auto frame = window_->shown_frame();
  EXPECT_EQ(frame->scan_count, 40);
  // room_record(12) is at x = 6 m; the SLAM mean follows the odometry within its noise.
  EXPECT_NEAR(frame->record->odometry->pose.x, 6.0, 1e-3);
  EXPECT_NEAR(frame->robot_world.x, 6.0, 0.1);
  // The window was framed on scan 0; every point of scan 12 is still in the room.
  const QImage img = grab_widget(*window_->scene_view()).convertToFormat(QImage::Format_RGB32);
  ASSERT_FALSE(img.isNull());
  EXPECT_GT(scan_points_on_screen(*window_, img), 0.95);
  // Away from the walls (the room's centre line far behind the robot) only background.
  const QPointF empty = window_->scene_view()->widget_pos_of({3.0, 2.0});
  EXPECT_EQ(test::count_color_near(img, empty, 4, palette::scan_points(), 60.0), 0);
  EXPECT_GT(test::count_color_near(img, empty, 4, palette::background(), 4.0), 70);
}

TEST_F(MainWindowTest, HiddenLayersAreNotDrawn) {
  window_->apply_layers({LayerId::kRobot});
  window_->scene_view()->update();
  const QImage img = grab_widget(*window_->scene_view()).convertToFormat(QImage::Format_RGB32);
  EXPECT_LT(scan_points_on_screen(*window_, img), 0.02);
  EXPECT_LT(scan_points_on_screen(*window_, img, palette::history_points()), 0.02);
  window_->apply_layers({LayerId::kScan});
  const QImage img2 = grab_widget(*window_->scene_view()).convertToFormat(QImage::Format_RGB32);
  EXPECT_GT(scan_points_on_screen(*window_, img2), 0.95);
}

// Issue 8: no QOpenGLWidget anywhere in the window. One would make Qt compose the whole window
// through OpenGL on every update of any widget (under Xvfb's software OpenGL that cost more
// than the scene's render); the VTK views are raster widgets painting their read-back image,
// and the window's own grab shows the scene.
TEST_F(MainWindowTest, ComposesWithoutOpenGLWidgets) {
  EXPECT_TRUE(window_->findChildren<QOpenGLWidget*>().isEmpty());
  window_->seek(12);
  QString error;
  ASSERT_TRUE(wait_for_frame(*window_, 12, 20000, &error)) << error.toStdString();
  const QImage img = grab_widget(*window_).convertToFormat(QImage::Format_RGB32);
  const QPointF offset = window_->scene_view()->mapTo(window_.get(), QPoint(0, 0));
  EXPECT_GT(scan_points_on_screen(*window_, img, {}, offset), 0.95);
}

TEST_F(MainWindowTest, PlaysAsFastAsPossibleToTheEnd) {
  window_->playback_bar()->set_speed_index(static_cast<int>(PlaybackBar::kSpeeds.size()) - 1);
  window_->play();
  QString error;
  ASSERT_TRUE(wait_for_frame(*window_, 39, 20000, &error)) << error.toStdString();
  EXPECT_EQ(window_->shown_frame()->index, 39);
}

TEST_F(MainWindowTest, ScreenshotFileDecodesToTheWindow) {
  const std::string out = test::temp_dir("screenshot_file") + "/shot.png";
  const QImage grabbed = grab_widget(*window_);
  QString error;
  ASSERT_TRUE(save_png(grabbed, QString::fromStdString(out), &error)) << error.toStdString();
  QImage back(QString::fromStdString(out));
  ASSERT_FALSE(back.isNull());
  EXPECT_EQ(back.size(), window_->size() * window_->devicePixelRatio());
  // The scene is inside the window: scan points show in the saved file too.
  const QPoint offset = window_->scene_view()->mapTo(window_.get(), QPoint(0, 0));
  EXPECT_GT(scan_points_on_screen(*window_, back.convertToFormat(QImage::Format_RGB32), {},
                                  QPointF(offset)),
            0.95);
}

}  // namespace
}  // namespace parkmap::studio
