// The map SVG export (core/io/svg_export.h) decodes with Qt's SVG renderer, and the rendered
// picture shows the vehicles and the trajectory where they are in the world (y up).
#include <gtest/gtest.h>

#include <QByteArray>
#include <QImage>
#include <QPainter>
#include <QSvgRenderer>

#include "core/io/export_style.h"
#include "core/io/svg_export.h"
#include "tests/widgets/gui_test_env.h"

namespace parkmap {
namespace {

QColor qcolor(const export_style::Rgb& c) { return QColor(c.r, c.g, c.b); }

// Two vehicles and a straight trajectory; extent x [-3, 23], y [-9.25, 8] with the 3 m margin.
VehicleMap small_map() {
  VehicleMap map;
  MapVehicle a;
  a.id = 1;
  a.pose = Pose2(5.0, 4.1, 0.0);
  MapVehicle b;
  b.id = 22;
  b.pose = Pose2(12.0, -4.0, kPi / 2);
  map.vehicles = {a, b};
  for (int i = 0; i <= 20; ++i) map.trajectory.push_back({double(i), Pose2(i, 0.0, 0.0)});
  return map;
}

// Pixel of world (x, y) at s px/m in that extent.
QPoint px(double x, double y, double s) {
  return {static_cast<int>((x + 3.0) * s), static_cast<int>((8.0 - y) * s)};
}

TEST(SvgExportRender, QSvgRendererDrawsTheVehiclesWhereTheyAre) {
  PARKMAP_REQUIRE_DISPLAY();
  const VehicleMap map = small_map();
  const std::string svg = map_to_svg(map, {{1.0, 3.0}});
  QSvgRenderer renderer(QByteArray::fromStdString(svg));
  ASSERT_TRUE(renderer.isValid());
  EXPECT_EQ(renderer.viewBoxF(), QRectF(0.0, 0.0, 260.0, 172.5));  // 26 m x 17.25 m at 10 px/m
  EXPECT_EQ(renderer.defaultSize().width(), 260);
  // Render at twice the size: the SVG scales.
  QImage img(520, 345, QImage::Format_ARGB32);
  img.fill(Qt::transparent);
  {
    QPainter p(&img);
    renderer.render(&p, QRectF(0, 0, 520, 345));
  }
  const double s = 20.0;
  const QColor fill = qcolor(export_style::kVehicleFill);
  const QColor background = qcolor(export_style::kBackground);
  for (const auto& v : map.vehicles) {
    SCOPED_TRACE(v.id);
    for (double along : {-1.5, 1.5}) {  // inside, clear of the id text at the centre
      const Eigen::Vector2d w = v.pose.transform({along, 0.0});
      EXPECT_LT(test::color_distance(img.pixelColor(px(w.x(), w.y(), s)), fill), 3.0);
    }
    for (double along : {-2.8, 2.8}) {  // half a metre beyond the ends
      const Eigen::Vector2d w = v.pose.transform({along, 0.0});
      EXPECT_LT(test::color_distance(img.pixelColor(px(w.x(), w.y(), s)), background), 3.0);
    }
    // The id is drawn as text near the centre: dark pixels there.
    const Eigen::Vector2d c = v.pose.translation();
    EXPECT_GT(
        test::count_color_near(img, px(c.x(), c.y(), s), 8, qcolor(export_style::kText), 80.0), 0);
  }
  // Vehicle 22 stands upright (theta = pi/2): 1.5 m above its centre is inside, 1.5 m to the
  // side is not. With y flipped this would fail.
  EXPECT_LT(test::color_distance(img.pixelColor(px(12.0, -2.5, s)), fill), 3.0);
  EXPECT_LT(test::color_distance(img.pixelColor(px(13.5, -4.0, s)), background), 3.0);
  // The trajectory along y = 0 and the scan point at (1, 3) (inside the extent).
  EXPECT_GT(
      test::count_color_near(img, px(10.0, 0.0, s), 2, qcolor(export_style::kTrajectory), 30.0), 0);
  EXPECT_GT(
      test::count_color_near(img, px(1.0, 3.0, s), 1, qcolor(export_style::kScanPoints), 30.0), 0);
  EXPECT_LT(test::color_distance(img.pixelColor(px(10.0, 2.0, s)), background), 3.0);
}

}  // namespace
}  // namespace parkmap
