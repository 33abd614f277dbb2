// The studio on Victoria Park (issue 10): tree landmarks chosen from the source, the map's trees,
// the current scan's trunks and the GPS fixes drawn where they are.
#include <gtest/gtest.h>

#include <QImage>

#include "app/studio/gps_overlay.h"
#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "tests/test_paths.h"
#include "tests/widgets/gui_test_env.h"
#include "widgets/palette.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {
namespace {

constexpr int kScan = 900;  // 3 min into the run: a few hundred metres, ~100 trees

class VictoriaParkView : public ::testing::Test {
 protected:
  void SetUp() override {
    PARKMAP_REQUIRE_DISPLAY();
    PARKMAP_REAL_DATA(zip, "victoria_park/victoria_park_ascii.zip");
    window_ = std::make_unique<MainWindow>(/*persist_settings=*/false);
    window_->resize(1200, 800);
    window_->show();
    window_->open_log(QString::fromStdString(zip));
    QString error;
    ASSERT_TRUE(wait_for_frame(*window_, 0, 120000, &error)) << error.toStdString();
    window_->seek(kScan);
    ASSERT_TRUE(wait_for_frame(*window_, kScan, 120000, &error)) << error.toStdString();
    window_->fit_to_map();
  }

  QImage scene_with(std::initializer_list<LayerId> layers) {
    window_->apply_layers(std::vector<LayerId>(layers));
    window_->scene_view()->update();
    return grab_widget(*window_->scene_view()).convertToFormat(QImage::Format_RGB32);
  }

  // Fraction of `points` inside the scene with pixels of `color` within 2 px of them.
  double drawn_fraction(const QImage& img, const std::vector<Eigen::Vector2d>& points,
                        const QColor& color, int* inside_out = nullptr) {
    const QRectF clip = QRectF(img.rect()).adjusted(3, 3, -4, -4);
    int hits = 0, inside = 0;
    for (const auto& p : points) {
      const QPointF px = window_->scene_view()->widget_pos_of(p);
      if (!clip.contains(px)) continue;
      ++inside;
      if (test::count_color_near(img, px, 2, color, 60.0) > 0) ++hits;
    }
    if (inside_out) *inside_out = inside;
    return inside > 0 ? static_cast<double>(hits) / inside : 0.0;
  }

  std::unique_ptr<MainWindow> window_;
};

TEST_F(VictoriaParkView, MapsTreesAndDrawsThemWithTheGps) {
  const auto frame = window_->shown_frame();
  ASSERT_TRUE(frame && frame->pipeline);
  const Frame& f = *frame->pipeline;
  // The source suggests trees (pipeline.landmarks = -1): trunks, no vehicle detection shown.
  ASSERT_TRUE(f.landmarks);
  EXPECT_EQ(f.landmarks->kind, LandmarkKind::kTrees);
  EXPECT_FALSE(f.landmarks->trees.empty());
  EXPECT_TRUE(!frame->detection || frame->detection->hypotheses.empty());
  ASSERT_TRUE(f.map);
  EXPECT_TRUE(f.map->vehicles.empty());
  ASSERT_GT(f.map->trees.size(), 30u);

  // The map's trees (circles at least 0.4 m across) where they are.
  std::vector<Eigen::Vector2d> trees;
  for (const auto& t : f.map->trees) trees.push_back(t.position);
  int inside = 0;
  const QImage map_only = scene_with({LayerId::kMap});
  EXPECT_GT(drawn_fraction(map_only, trees, palette::map_vehicle(), &inside), 0.9);
  EXPECT_GT(inside, 30);  // fit_to_map framed the whole map
  // Hidden, they are gone.
  EXPECT_LT(drawn_fraction(scene_with({LayerId::kRobot}), trees, palette::map_vehicle()), 0.05);

  // This scan's trunks, in the world through the sensor pose.
  std::vector<Eigen::Vector2d> trunks;
  for (const auto& t : f.landmarks->trees)
    trunks.push_back(frame->sensor_world.transform(t.centre));
  EXPECT_GT(drawn_fraction(scene_with({LayerId::kTrunks}), trunks, palette::trunk()), 0.9);

  // The GPS fixes so far, aligned to the mean trajectory, lie along it (the GPS of Victoria
  // Park fits the SLAM trajectory within a few metres: docs/victoria_park.md).
  ASSERT_TRUE(frame->gps);
  EXPECT_GT(frame->gps->size(), 900u);
  const GpsOverlay o =
      align_gps(f.mean_trajectory, *frame->gps, frame->record->scan.sensor_in_robot.translation());
  ASSERT_GT(o.fixes_world.size(), 50u);
  EXPECT_LT(o.rmse_m, 4.0);
  EXPECT_GT(drawn_fraction(scene_with({LayerId::kGps}), o.fixes_world, palette::gps()), 0.9);
}

}  // namespace
}  // namespace parkmap::studio
