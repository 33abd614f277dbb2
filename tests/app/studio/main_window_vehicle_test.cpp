// The studio's map vehicles under Xvfb (issue 19): each is labelled with its id, class and
// length; a click at a map vehicle's screen position opens the Vehicle dock with its tile and
// the scans that saw it, and clicking one of those scans seeks there.
#include <gtest/gtest.h>

#include <QImage>
#include <QListWidget>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>

#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/vehicle_panel.h"
#include "core/io/contact_sheet.h"
#include "core/sim/presets.h"
#include "core/sim/simulated_log.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/scene/slam_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {
namespace {

using test::wait_until;

TEST(MainWindowVehicle, ClickingAMapVehicleShowsItsTileAndScans) {
  PARKMAP_REQUIRE_DISPLAY();
  const std::string dir = test::temp_dir("main_window_vehicle");
  SimOptions o;
  o.scans = 300;
  write_simulated_log(preset_layout("garage"), o, 1, dir + "/garage.log", dir + "/truth.json");
  MainWindow w(false);
  w.resize(1200, 800);
  w.show();
  w.open_log(QString::fromStdString(dir + "/garage.log"));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  w.seek(299);  // the refined map, along the refined trajectory
  ASSERT_TRUE(wait_for_frame(w, 299, 60000, &error)) << error.toStdString();
  const auto frame = w.shown_frame();
  ASSERT_TRUE(frame->pipeline && frame->pipeline->map);
  ASSERT_TRUE(frame->map_trajectory && !frame->map_trajectory->empty());
  const VehicleMap& map = *frame->pipeline->map;
  ASSERT_FALSE(map.vehicles.empty());

  // The labels: one per vehicle, with its id (and class and length when it has a class).
  SceneView* scene = w.scene_view();
  ASSERT_EQ(scene->label_count(LayerId::kMap), static_cast<int>(map.vehicles.size()));
  for (size_t i = 0; i < map.vehicles.size(); ++i)
    EXPECT_EQ(scene->label_text(LayerId::kMap, static_cast<int>(i)),
              map_vehicle_label(map.vehicles[i]));

  // A click at the screen position of a vehicle's centre (framed on the map first).
  w.fit_to_map();
  QCoreApplication::processEvents();
  const MapVehicle& v = map.vehicles.front();
  const QPoint at = scene->widget_pos_of(v.pose.translation()).toPoint();
  ASSERT_TRUE(scene->rect().contains(at));
  QSignalSpy inspected(&w, &MainWindow::vehicle_inspected);
  QTest::mouseClick(scene, Qt::LeftButton, Qt::NoModifier, at);
  ASSERT_TRUE(wait_until([&] { return inspected.count() > 0; }, 20.0));
  EXPECT_EQ(inspected.front().front().toInt(), v.id);
  VehiclePanel* panel = w.vehicle_panel();
  ASSERT_NE(panel, nullptr);
  EXPECT_TRUE(panel->isVisible());
  EXPECT_EQ(panel->vehicle_id(), v.id);
  EXPECT_TRUE(panel->caption().startsWith(QStringLiteral("vehicle %1 (").arg(v.id)))
      << panel->caption().toStdString();
  // The tile shows scan points (kContactSheetPoint) where the scans placed them: on the box's
  // outline, i.e. within 0.3 m of it (320 px over 12 m: 26.7 px/m).
  const QImage tile = panel->tile().convertToFormat(QImage::Format_RGB888);
  ASSERT_EQ(tile.width(), 320);
  const QColor point(kContactSheetPoint.r, kContactSheetPoint.g, kContactSheetPoint.b);
  int near_box = 0, far = 0;
  const double px_per_m = 320.0 / 12.0;
  for (int y = 40; y < 300; ++y) {  // below the caption band, above the scale bar
    for (int x = 0; x < 320; ++x) {
      if (tile.pixelColor(x, y) != point) continue;
      const double lx = (x + 0.5 - 160.0) / px_per_m, ly = (160.0 - y - 0.5) / px_per_m;
      const double dx = std::abs(lx) - 0.5 * v.length_m, dy = std::abs(ly) - 0.5 * v.width_m;
      const double outside = std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
      const double inside = std::min(std::max(dx, dy), 0.0);
      (std::abs(outside + inside) < 0.3 ? near_box : far) += 1;
    }
  }
  EXPECT_GT(near_box, 50) << far;
  ASSERT_GT(panel->scan_list()->count(), 0);

  // The scans that saw it lie within the time the map saw it (give or take a scan's period).
  const int index = panel->scan_list()->item(0)->data(Qt::UserRole).toInt();
  EXPECT_GE(index, 0);
  EXPECT_LE(index, 299);

  // Clicking a scan of the list seeks there.
  QListWidget* list = panel->scan_list();
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier,
                    list->visualItemRect(list->item(0)).center());
  ASSERT_TRUE(wait_for_frame(w, index, 60000, &error)) << error.toStdString();
  EXPECT_EQ(w.shown_frame()->index, index);

  // Nowhere near a vehicle: nothing to inspect.
  EXPECT_FALSE(w.inspect_vehicle_at({1e4, 1e4}));
}

}  // namespace
}  // namespace parkmap::studio
