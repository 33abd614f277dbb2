// The studio window's interaction features under Xvfb: keyboard shortcuts, playback speeds,
// drag and drop of logs and presets, hover tooltips with the rejection reason and support,
// QSettings (layout and last files restored), --params errors.
#include <gtest/gtest.h>

#include <QDockWidget>
#include <QMimeData>
#include <QSettings>
#include <QTest>
#include <QToolTip>
#include <QUrl>

#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/screenshot.h"
#include "core/io/params_json.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/param_panel.h"
#include "widgets/playback_bar.h"
#include "widgets/scene/detection_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {
namespace {

using test::wait_until;

void drop_file(MainWindow& w, const QString& path) {
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(path)});
  QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &enter);
  ASSERT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &drop);
}

class WindowFeatures : public ::testing::Test {
 protected:
  void SetUp() override {
    PARKMAP_REQUIRE_DISPLAY();
    dir_ = test::temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    log_ = QString::fromStdString(dir_ + "/room.log");
    test::write_room_log(log_.toStdString(), 40);
  }
  std::string dir_;
  QString log_;
};

TEST_F(WindowFeatures, ShortcutsStepAndPlay) {
  MainWindow w(false);
  w.resize(1000, 700);
  w.show();
  w.open_log(log_);
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  w.activateWindow();
  if (!QTest::qWaitForWindowActive(&w)) GTEST_SKIP() << "the window cannot become active here";
  QTest::keyClick(&w, Qt::Key_Right);
  EXPECT_TRUE(wait_for_frame(w, 1, 5000, &error)) << error.toStdString();
  QTest::keyClick(&w, Qt::Key_Right, Qt::ShiftModifier);
  EXPECT_TRUE(wait_for_frame(w, 11, 5000, &error)) << error.toStdString();
  QTest::keyClick(&w, Qt::Key_Left, Qt::ShiftModifier);
  EXPECT_TRUE(wait_for_frame(w, 1, 5000, &error)) << error.toStdString();
  QTest::keyClick(&w, Qt::Key_Left);
  EXPECT_TRUE(wait_for_frame(w, 0, 5000, &error)) << error.toStdString();
  QTest::keyClick(&w, Qt::Key_Space);
  EXPECT_TRUE(wait_until([&] { return w.playback_bar()->playing(); }, 5.0));
  QTest::keyClick(&w, Qt::Key_Space);
  EXPECT_TRUE(wait_until([&] { return !w.playback_bar()->playing(); }, 5.0));
}

TEST_F(WindowFeatures, SpeedsFromAQuarterTo16xAndAsFastAsPossible) {
  MainWindow w(false);
  PlaybackBar& bar = *w.playback_bar();
  std::vector<double> speeds;
  for (int i = 0; i < 20; ++i) {
    bar.set_speed_index(i);
    if (speeds.empty() || bar.speed() != speeds.back()) speeds.push_back(bar.speed());
  }
  ASSERT_GE(speeds.size(), 3u);
  EXPECT_DOUBLE_EQ(speeds.front(), 0.25);
  EXPECT_DOUBLE_EQ(speeds[speeds.size() - 2], 16.0);
  EXPECT_DOUBLE_EQ(speeds.back(), 0.0);  // as fast as possible
  bar.set_loop(true);
  EXPECT_TRUE(bar.loop());
}

TEST_F(WindowFeatures, DroppedLogOpensAndDroppedPresetLoads) {
  MainWindow w(false);
  w.resize(1000, 700);
  w.show();
  int scans = -1;
  QObject::connect(&w, &MainWindow::log_opened, [&](const QString&, int n) { scans = n; });
  drop_file(w, log_);
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  EXPECT_EQ(scans, 40);

  Params p;
  p.vehicle.length_m = 5.25;
  const std::string preset = dir_ + "/long_cars.json";
  save_params_file(preset, p);
  drop_file(w, QString::fromStdString(preset));
  EXPECT_DOUBLE_EQ(w.param_panel()->params().vehicle.length_m, 5.25);
  EXPECT_TRUE(wait_until(
      [&] { return w.worker() && w.shown_frame() && w.shown_frame()->vehicle.length_m == 5.25; },
      10.0));
}

TEST_F(WindowFeatures, HoverNamesTheRejectionReasonAndSupport) {
  MainWindow w(false);
  w.resize(1200, 800);
  w.show();
  w.open_log(QString::fromStdString(test::source_dir() + "/resources/demo.log.gz"));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  w.seek(700);
  ASSERT_TRUE(wait_for_frame(w, 700, 30000, &error)) << error.toStdString();
  const auto f = w.shown_frame();
  ASSERT_TRUE(f && f->detection);
  bool saw_accepted = false, saw_rejected = false;
  for (size_t i = 0; i < f->detection->hypotheses.size(); ++i) {
    const auto& h = f->detection->hypotheses[i];
    const Eigen::Vector2d at = f->sensor_world.transform(h.box.pose.translation());
    // Only where this hypothesis is the one picked (the smallest outer box around the point).
    const auto picked = hypothesis_at(*f->detection, f->sensor_world, at);
    if (!picked || *picked != static_cast<int>(i)) continue;
    emit w.scene_view()->cursor_world_moved(at.x(), at.y());
    ASSERT_TRUE(wait_until([] { return QToolTip::isVisible(); }, 2.0));
    const QString tip = QToolTip::text();
    EXPECT_EQ(tip.toStdString(), describe_hypothesis(h));
    EXPECT_TRUE(tip.contains("support")) << tip.toStdString();
    (h.accepted ? saw_accepted : saw_rejected) = true;
    if (saw_accepted && saw_rejected) break;
  }
  EXPECT_TRUE(saw_accepted);
  EXPECT_TRUE(saw_rejected);
}

TEST_F(WindowFeatures, SettingsRestoreTheLayoutAndTheLastLog) {
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                     QString::fromStdString(dir_ + "/settings"));
  QSettings().clear();
  {
    MainWindow w(/*persist_settings=*/true);
    w.resize(1000, 700);
    w.show();
    w.open_log(log_);
    QString error;
    ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
    w.findChild<QDockWidget*>("dock_stats")->hide();
    w.close();  // saves the layout
  }
  EXPECT_EQ(QSettings().value("files/last_log").toString(), log_);
  MainWindow again(true);
  again.show();
  EXPECT_FALSE(again.findChild<QDockWidget*>("dock_stats")->isVisible());
  EXPECT_TRUE(again.findChild<QDockWidget*>("dock_params")->isVisible());
  QSettings().clear();
  QSettings::setDefaultFormat(QSettings::NativeFormat);
}

}  // namespace
}  // namespace parkmap::studio
