// What a new user trips on (issue 21, item 4), in the real window under Xvfb: layers and
// parameters that do not apply to the log are hidden or disabled (and follow a change of the
// landmark kind), a headless screenshot's statistics plot the history up to the shown scan,
// the title names the log, Help lists the shortcuts, File > Open recent remembers logs and
// drops missing ones with a message.
#include <gtest/gtest.h>

#include <QAction>
#include <QCheckBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>

#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/shortcuts_dialog.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/layer_panel.h"
#include "widgets/param_panel.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"
#include "widgets/time_plot.h"

namespace parkmap::studio {
namespace {

using test::wait_until;

class WindowTrips : public ::testing::Test {
 protected:
  void SetUp() override {
    PARKMAP_REQUIRE_DISPLAY();
    dir_ = test::temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    log_ = QString::fromStdString(dir_ + "/room.log");
    test::write_room_log(log_.toStdString(), 40);
  }
  void open(MainWindow& w) {
    w.resize(1200, 800);
    w.show();
    w.open_log(log_);
    QString error;
    ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  }
  std::string dir_;
  QString log_;
};

TEST_F(WindowTrips, AVehicleLogHidesTreeAndGpsLayersAndTreeParameters) {
  MainWindow w(false);
  open(w);
  EXPECT_EQ(w.log_traits().landmarks, LandmarkKind::kVehicles);
  EXPECT_FALSE(w.log_traits().has_gps);
  for (const LayerId id : {LayerId::kTrunks, LayerId::kGps, LayerId::kTruth, LayerId::kTruthPath}) {
    SCOPED_TRACE(std::string(layer_info(id).name));
    EXPECT_TRUE(w.scene_view()->layer_visible(id));  // on by default, but ...
    EXPECT_FALSE(w.scene_view()->layer_drawn(id));   // ... not drawn
    EXPECT_FALSE(w.layer_panel()->check_box(id)->isVisible());
    EXPECT_FALSE(w.layer_action(id)->isEnabled());
    EXPECT_FALSE(w.layer_action(id)->toolTip().isEmpty());
  }
  EXPECT_TRUE(w.scene_view()->layer_drawn(LayerId::kAccepted));
  EXPECT_TRUE(w.layer_panel()->check_box(LayerId::kAccepted)->isVisible());
  EXPECT_FALSE(w.param_panel()->field_enabled("tree.max_range_m"));
  EXPECT_TRUE(w.param_panel()->field_enabled("histogram.peak_threshold"));

  // Mapping tree trunks on the same log: after the re-run the vehicle detection's layers and
  // parameters go, the tree ones come.
  ASSERT_TRUE(w.param_panel()->set_value("pipeline.landmarks", 1));
  ASSERT_TRUE(wait_until([&] { return w.log_traits().landmarks == LandmarkKind::kTrees; }, 20.0));
  EXPECT_FALSE(w.scene_view()->layer_drawn(LayerId::kAccepted));
  EXPECT_FALSE(w.layer_panel()->check_box(LayerId::kAccepted)->isVisible());
  EXPECT_TRUE(w.scene_view()->layer_drawn(LayerId::kTrunks));
  EXPECT_TRUE(w.param_panel()->field_enabled("tree.max_range_m"));
  EXPECT_FALSE(w.param_panel()->field_enabled("histogram.peak_threshold"));
  EXPECT_FALSE(w.param_panel()->field_enabled("slam.association_radius_m"));
  EXPECT_TRUE(w.param_panel()->field_enabled("pipeline.landmarks"));  // the way back
}

TEST_F(WindowTrips, AHeadlessScreenshotPlotsTheHistoryUpToItsScan) {
  MainWindow w(false);
  w.resize(1200, 800);
  w.show();
  w.open_log(log_);
  StudioOptions options;
  options.frame = 30;
  options.screenshot = dir_ + "/shot.png";
  ASSERT_EQ(run_single_screenshot(w, options), kExitOk);
  ASSERT_TRUE(QFile::exists(QString::fromStdString(options.screenshot)));
  // Only scans 0 and 30 were shown; the plots have every scan in between.
  StatsView& stats = *w.stats_view();
  EXPECT_EQ(stats.neff_plot()->sample_count(0), 31);
  EXPECT_EQ(stats.timing_plot()->sample_count(0), 31);
  EXPECT_GT(stats.match_plot()->sample_count(0), 1);
  // Back to scan 10: the plots end there.
  w.seek(10);
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 10, 20000, &error)) << error.toStdString();
  EXPECT_EQ(stats.neff_plot()->sample_count(0), 11);
  // Scan 0 has no history: the plot says so (one sample, no line).
  w.seek(0);
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  EXPECT_EQ(stats.neff_plot()->sample_count(0), 1);
  EXPECT_TRUE(stats.neff_plot()->empty_text().contains("no samples"));
}

TEST_F(WindowTrips, TheTitleNamesTheLog) {
  MainWindow w(false);
  open(w);
  EXPECT_TRUE(wait_until([&] { return w.windowTitle().startsWith("room.log"); }, 5.0))
      << w.windowTitle().toStdString();
  EXPECT_TRUE(w.windowTitle().contains("parkmap-studio"));
}

TEST_F(WindowTrips, HelpListsTheKeyboardShortcuts) {
  MainWindow w(false);
  w.show();
  const auto entries = window_shortcuts(w);
  auto has = [&](const QKeySequence& keys, const QString& what) {
    for (const auto& e : entries) {
      if (e.keys == keys && e.what == what) return true;
    }
    return false;
  };
  EXPECT_TRUE(has(QKeySequence(Qt::Key_Space), "Play / pause"));
  EXPECT_TRUE(has(QKeySequence(Qt::SHIFT | Qt::Key_Right), "10 scans forward"));
  EXPECT_TRUE(has(QKeySequence::Open, "Open log..."));
  EXPECT_TRUE(has(QKeySequence(Qt::CTRL | Qt::Key_E), "Export map..."));
  EXPECT_TRUE(has(QKeySequence(Qt::Key_M), "Measure distance and bearing"));
  EXPECT_TRUE(has(QKeySequence::HelpContents, "Keyboard shortcuts"));
  w.show_shortcuts();
  auto* dialog = w.findChild<ShortcutsDialog*>();
  ASSERT_NE(dialog, nullptr);
  EXPECT_TRUE(dialog->isVisible());
  EXPECT_EQ(dialog->table()->rowCount(), static_cast<int>(entries.size()));
  dialog->close();
}

TEST_F(WindowTrips, OpenRecentRemembersLogsAndDropsMissingOnes) {
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                     QString::fromStdString(dir_ + "/settings"));
  QSettings().clear();
  {
    MainWindow w(/*persist_settings=*/true);
    open(w);
    ASSERT_TRUE(wait_until([&] { return w.windowTitle().startsWith("room.log"); }, 5.0));
    w.fill_recent_menu();
    QStringList listed;
    for (QAction* a : w.recent_menu()->actions()) {
      if (a->data().isValid()) listed << a->data().toString();
    }
    EXPECT_EQ(listed, QStringList({QFileInfo(log_).canonicalFilePath()}));

    ASSERT_TRUE(QFile::remove(log_));
    w.fill_recent_menu();
    EXPECT_TRUE(w.statusBar()->currentMessage().contains("not found"))
        << w.statusBar()->currentMessage().toStdString();
    EXPECT_TRUE(w.statusBar()->currentMessage().contains("room.log"));
    ASSERT_FALSE(w.recent_menu()->actions().isEmpty());
    EXPECT_FALSE(w.recent_menu()->actions().front()->isEnabled());  // "(none)"
  }
  QSettings().clear();
  QSettings::setDefaultFormat(QSettings::NativeFormat);
}

}  // namespace
}  // namespace parkmap::studio
