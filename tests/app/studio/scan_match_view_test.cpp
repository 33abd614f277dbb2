// The scan match and the loop closures in the studio window (issues 17 and 18): on the room log
// with two scans without returns, the timeline is marked where the scan match was rejected, the
// scan-match layer draws the submap and the matched scan, the statistics panel shows the score
// and plots it; on the demo log's last scan the loop-closure layer draws the refinement's
// closures.
#include <gtest/gtest.h>

#include <vtkPolyData.h>
#include <QImage>

#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "core/grid/grid_map.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/marked_slider.h"
#include "widgets/palette.h"
#include "widgets/playback_bar.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"
#include "widgets/time_plot.h"

namespace parkmap::studio {
namespace {

bool near_one_of(int64_t v, std::initializer_list<int64_t> options) {
  return std::find(options.begin(), options.end(), v) != options.end();
}

TEST(StudioScanMatch, RejectedMatchesAreMarkedOnTheTimelineAndTheLayerDrawsTheMatch) {
  PARKMAP_REQUIRE_DISPLAY();
  const std::string dir = test::temp_dir("scan_match_view");
  const std::string log = dir + "/room.log";
  // Two pairs of scans without returns: at least one of each pair is an update step.
  test::write_room_log(log, 26, {10, 11, 20, 21});
  MainWindow w(/*persist_settings=*/false);
  w.resize(1200, 800);
  w.show();
  w.open_log(QString::fromStdString(log));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  w.seek(25);
  ASSERT_TRUE(wait_for_frame(w, 25, 20000, &error)) << error.toStdString();
  const auto shown = w.shown_frame();
  ASSERT_TRUE(shown && shown->pipeline && shown->pipeline->rejected_links);
  const std::vector<int64_t>& rejected = *shown->pipeline->rejected_links;
  ASSERT_FALSE(rejected.empty());
  bool first = false, second = false;
  for (const int64_t k : rejected) {
    EXPECT_TRUE(near_one_of(k, {10, 11, 20, 21})) << "rejected at scan " << k;
    first = first || near_one_of(k, {10, 11});
    second = second || near_one_of(k, {20, 21});
  }
  EXPECT_TRUE(first && second);

  // The timeline: one mark per rejected scan, drawn in the rejection colour at its position.
  PlaybackBar& bar = *w.playback_bar();
  EXPECT_EQ(bar.marks(), std::vector<int>(rejected.begin(), rejected.end()));
  MarkedSlider& slider = *bar.slider();
  const QImage img = slider.grab().toImage().convertToFormat(QImage::Format_RGB32);
  const int x = slider.mark_x(static_cast<int>(rejected.front()));
  int red = 0;
  for (int y = 0; y < img.height(); ++y) {
    if (test::color_distance(img.pixelColor(x, y), palette::rejected_match()) < 60.0) ++red;
  }
  EXPECT_GT(red, 2);

  // The layer: the last update step's submap and its matched scan.
  const ScanLinkView* link = shown->pipeline->scan_link.get();
  ASSERT_NE(link, nullptr);
  EXPECT_FALSE(link->rejected());
  EXPECT_FALSE(link->scan_world.empty());
  EXPECT_FALSE(link->submap_world.empty());
  vtkPolyData* poly = w.scene_view()->layer(LayerId::kScanMatch).data();
  ASSERT_NE(poly, nullptr);
  EXPECT_EQ(poly->GetNumberOfPoints(),
            static_cast<vtkIdType>(link->scan_world.size() + link->submap_world.size()));
  // The matched scan's colour is on screen at its points.
  w.apply_layers({LayerId::kScanMatch});
  w.fit_to_frame();
  SceneView& scene = *w.scene_view();
  const QImage s = grab_widget(scene).convertToFormat(QImage::Format_RGB32);
  int inside = 0, hits = 0;
  for (const auto& p : link->scan_world) {
    const QPointF px = scene.widget_pos_of(p);
    if (!QRectF(s.rect()).adjusted(3, 3, -4, -4).contains(px)) continue;
    ++inside;
    if (test::count_color_near(s, px, 2, palette::matched_scan(), 60.0) > 0) ++hits;
  }
  ASSERT_GT(inside, 20);
  EXPECT_GT(static_cast<double>(hits) / inside, 0.8);

  // The statistics: the score and outcome of the link, the rejections so far, the plot.
  const QString text = w.stats_view()->value("scan match");
  EXPECT_TRUE(text.contains(QString("score %1").arg(link->match.score, 0, 'f', 3)))
      << text.toStdString();
  EXPECT_TRUE(text.contains(QString("; %1 rejected").arg(rejected.size()))) << text.toStdString();
  EXPECT_GT(w.stats_view()->match_plot()->sample_count(0), 0);
}

TEST(StudioScanMatch, TheDemoLogsLastScanDrawsTheLoopClosuresAndTheGrid) {
  PARKMAP_REQUIRE_DISPLAY();
  MainWindow w(/*persist_settings=*/false);
  w.resize(1200, 800);
  w.show();
  w.open_log(QString::fromStdString(test::source_dir() + "/resources/demo.log.gz"));
  QString error;
  ASSERT_TRUE(wait_for_frame(w, 0, 20000, &error)) << error.toStdString();
  const int last = w.shown_frame()->scan_count - 1;
  w.seek(last);
  ASSERT_TRUE(wait_for_frame(w, last, 120000, &error)) << error.toStdString();
  const auto f = w.shown_frame();
  ASSERT_TRUE(f->pipeline && f->pipeline->loop_closures);
  const LoopClosureView& loops = *f->pipeline->loop_closures;
  ASSERT_FALSE(loops.links.empty());
  EXPECT_FALSE(loops.submap_origins.empty());
  vtkPolyData* poly = w.scene_view()->layer(LayerId::kLoopClosures).data();
  ASSERT_NE(poly, nullptr);
  // A line per closure and a square per submap origin.
  EXPECT_EQ(poly->GetNumberOfLines(),
            static_cast<vtkIdType>(loops.links.size() + loops.submap_origins.size()));
  EXPECT_TRUE(w.stats_view()
                  ->value("closures")
                  .contains(QString("%1 accepted").arg(loops.accepted_count())));
  // The occupancy grid under the map: a point per occupied cell.
  ASSERT_TRUE(f->pipeline->grid);
  const int occupied = f->pipeline->grid->count(GridMap::kOccupied);
  EXPECT_GT(occupied, 1000);
  vtkPolyData* grid = w.scene_view()->layer(LayerId::kGrid).data();
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->GetNumberOfVerts(), static_cast<vtkIdType>(occupied));
}

}  // namespace
}  // namespace parkmap::studio
