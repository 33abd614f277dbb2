// --screenshots: every view of the README set staged on the demo log and checked at known
// pixels (scan points, gating boxes, heat map and peaks, particles around the robot, map
// vehicles, plots), then written as decodable PNGs of the window's views.
#include "app/studio/screenshot_set.h"

#include <gtest/gtest.h>

#include <QDir>
#include <QImage>

#include "app/studio/main_window.h"
#include "app/studio/refined_frame.h"
#include "app/studio/screenshot.h"
#include "tests/app/studio/studio_test_helpers.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/histogram_view.h"
#include "widgets/palette.h"
#include "widgets/scene/detection_layers.h"
#include "widgets/scene/scan_layers.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"

namespace parkmap::studio {
namespace {

// Fraction of `points` (world) inside the view whose projected pixel has colour `c` nearby
// (within `r` pixels, tolerance `tol`); -1 when fewer than `min_inside` project inside.
double fraction_near(const SceneView& view, const QImage& img,
                     const std::vector<Eigen::Vector2d>& points, const QColor& c, int r, double tol,
                     int min_inside = 10) {
  const QRectF inner = QRectF(img.rect()).adjusted(r + 1, r + 1, -r - 2, -r - 2);
  int inside = 0, hits = 0;
  for (const auto& p : points) {
    const QPointF px = view.widget_pos_of(p);
    if (!inner.contains(px)) continue;
    ++inside;
    if (test::count_color_near(img, px, r, c, tol) > 0) ++hits;
  }
  return inside >= min_inside ? static_cast<double>(hits) / inside : -1.0;
}

// Fraction of pixels of `img` farther than 60 from the background colour.
double drawn_fraction(const QImage& img) {
  const QImage rgb = img.convertToFormat(QImage::Format_RGB32);
  int64_t drawn = 0;
  for (int y = 0; y < rgb.height(); y += 2) {
    for (int x = 0; x < rgb.width(); x += 2) {
      if (test::color_distance(rgb.pixelColor(x, y), palette::background()) > 60.0) ++drawn;
    }
  }
  return static_cast<double>(drawn) / (static_cast<double>(rgb.width() / 2) * (rgb.height() / 2));
}

// Points along the edges of a box (world frame): corners and edge midpoints.
void add_box_samples(const OrientedBox& b, std::vector<Eigen::Vector2d>& out) {
  const auto c = b.corners();
  for (size_t i = 0; i < c.size(); ++i) {
    out.push_back(0.5 * (c[i] + c[(i + 1) % c.size()]));
    out.push_back(0.25 * c[i] + 0.75 * c[(i + 1) % c.size()]);
  }
}

TEST(ScreenshotSet, EveryViewShowsItsContentAtKnownPixels) {
  PARKMAP_REQUIRE_DISPLAY();
  const QString dir = QString::fromStdString(test::temp_dir("screenshot_set"));
  MainWindow w(/*persist_settings=*/false);
  w.resize(1200, 800);
  w.show();
  w.open_log(QString::fromStdString(test::source_dir() + "/resources/demo.log.gz"));
  StudioOptions options;
  options.screenshots_dir = dir.toStdString();
  options.frame = 700;  // a scan among parked cars (skips the busiest-scan search)
  ScreenshotSet set(w, options);
  QString error;
  ASSERT_TRUE(set.choose_frame(&error)) << error.toStdString();
  EXPECT_EQ(set.frame(), 700);

  for (const QString& name : screenshot_set_names()) {
    SCOPED_TRACE(name.toStdString());
    QWidget* widget = set.stage(name, &error);
    ASSERT_NE(widget, nullptr) << error.toStdString();
    const QImage img = grab_widget(*widget).convertToFormat(QImage::Format_RGB32);
    ASSERT_FALSE(img.isNull());
    const auto f = w.shown_frame();
    ASSERT_TRUE(f && f->record);
    SceneView& scene = *w.scene_view();

    if (name == "overview.png" || name == "gating.png") {
      const QImage s = grab_widget(scene).convertToFormat(QImage::Format_RGB32);
      // Scan points are drawn in their cluster's colour; whatever it is, not background.
      const auto pts = scan_points_world(f->record->scan, f->sensor_world);
      int inside = 0, drawn = 0;
      for (const auto& p : pts) {
        const QPointF px = scene.widget_pos_of(p);
        if (!QRectF(s.rect()).adjusted(3, 3, -4, -4).contains(px)) continue;
        ++inside;
        bool any = false;
        for (int dy = -1; dy <= 1 && !any; ++dy) {
          for (int dx = -1; dx <= 1 && !any; ++dx) {
            any = test::color_distance(s.pixelColor(int(px.x()) + dx, int(px.y()) + dy),
                                       palette::background()) > 60.0;
          }
        }
        drawn += any ? 1 : 0;
      }
      ASSERT_GT(inside, 30);
      EXPECT_GT(static_cast<double>(drawn) / inside, 0.9);
    }
    if (name == "gating.png") {
      ASSERT_TRUE(f->detection);
      std::vector<Eigen::Vector2d> accepted;
      for (const auto& h : f->detection->hypotheses) {
        if (h.accepted) add_box_samples(to_world(h.outer_box, f->sensor_world), accepted);
      }
      ASSERT_FALSE(accepted.empty()) << "scan 700 of the demo has no accepted vehicle";
      EXPECT_GT(fraction_near(scene, img, accepted, palette::accepted_box(), 2, 60.0, 8), 0.7);
    }
    if (name == "histogram.png") {
      ASSERT_TRUE(f->detection && f->detection->histogram);
      auto* view = static_cast<HistogramView*>(widget);
      EXPECT_GT(drawn_fraction(img), 0.02);  // the compatible cells, around the segments
      // Each accepted peak has its marker (accepted colour) at its projected place.
      int peaks = 0, marked = 0;
      for (const auto& h : f->detection->hypotheses) {
        if (!h.accepted) continue;
        const auto px = view->widget_pos_of(h.box.pose.translation());
        if (!px) continue;
        ++peaks;
        if (test::count_color_near(img, *px, 8, palette::accepted_box(), 60.0) > 0) ++marked;
      }
      ASSERT_GT(peaks, 0);
      EXPECT_GE(static_cast<double>(marked) / peaks, 0.8);
    }
    if (name == "histogram_3d.png") {
      EXPECT_GT(drawn_fraction(img), 0.02);
    }
    if (name == "particles.png") {
      const QPointF robot = scene.widget_pos_of(f->robot_world.translation());
      EXPECT_GT(test::count_color_near(img, robot, 60, palette::particles(), 40.0), 5);
    }
    if (name == "scan_match.png") {
      ASSERT_TRUE(f->pipeline && f->pipeline->scan_link);
      const ScanLinkView& link = *f->pipeline->scan_link;
      EXPECT_FALSE(link.submap_world.empty());
      const QColor c = link.rejected() ? palette::rejected_match() : palette::matched_scan();
      EXPECT_GT(fraction_near(scene, img, link.scan_world, c, 2, 60.0), 0.7);
    }
    if (name == "online_map.png") {
      ASSERT_TRUE(f->online) << "the busy scan shows no online solve";
      EXPECT_LT(f->index, f->scan_count - 1);
      const Trajectory path = corrected_trajectory(*f);
      ASSERT_EQ(path.size(), static_cast<size_t>(f->index + 1));
      std::vector<Eigen::Vector2d> points;
      for (size_t i = 0; i < path.size(); i += 25) points.push_back(path[i].pose.translation());
      const QImage s = grab_widget(scene).convertToFormat(QImage::Format_RGB32);
      EXPECT_GT(fraction_near(scene, s, points, palette::graph_trajectory(), 2, 60.0), 0.5);
    }
    if (name == "loop_closures.png") {
      ASSERT_TRUE(f->pipeline && f->pipeline->loop_closures);
      const LoopClosureView& loops = *f->pipeline->loop_closures;
      std::vector<Eigen::Vector2d> accepted, origins;
      for (const auto& l : loops.links) {
        if (l.accepted) accepted.push_back(0.5 * (l.from.translation() + l.to.translation()));
      }
      for (const auto& o : loops.submap_origins) add_box_samples(OrientedBox{o, 0.8, 0.8}, origins);
      ASSERT_FALSE(origins.empty());
      EXPECT_GT(fraction_near(scene, img, origins, palette::submap_origin(), 2, 60.0, 4), 0.5);
      if (accepted.size() >= 3) {
        EXPECT_GT(fraction_near(scene, img, accepted, palette::loop_accepted(), 2, 60.0, 3), 0.5);
      }
    }
    if (name == "final_map.png") {
      EXPECT_EQ(f->index, f->scan_count - 1);
      ASSERT_TRUE(f->pipeline && f->pipeline->map);
      std::vector<Eigen::Vector2d> edges;
      for (const auto& v : f->pipeline->map->vehicles) add_box_samples(v.box(), edges);
      ASSERT_GT(f->pipeline->map->vehicles.size(), 10u);
      const QImage s = grab_widget(scene).convertToFormat(QImage::Format_RGB32);
      EXPECT_GT(fraction_near(scene, s, edges, palette::map_vehicle(), 2, 60.0), 0.7);
    }
    if (name == "statistics.png") {
      EXPECT_EQ(widget, w.stats_view());
      EXPECT_TRUE(w.stats_view()->value("scan").contains(QString::number(f->index)))
          << w.stats_view()->value("scan").toStdString();
      EXPECT_GT(drawn_fraction(img), 0.02);
    }
    if (name == "parameters.png") {
      EXPECT_GT(img.width(), 200);
      EXPECT_GT(drawn_fraction(img), 0.01);
    }
    ASSERT_TRUE(save_png(img, dir + "/" + name, &error)) << error.toStdString();
    EXPECT_EQ(QImage(dir + "/" + name).size(), img.size());
  }
}

}  // namespace
}  // namespace parkmap::studio
