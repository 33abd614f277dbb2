#include "core/io/png_export.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/io/diagnostic.h"
#include "core/io/export_style.h"
#include "tests/core/io/map_export_helpers.h"

namespace parkmap {
namespace {

namespace style = export_style;

// Pixel of world point (x, y) at s px/m for the sample map's extent (x from -8.9, y down from 11).
cv::Vec3b at(const cv::Mat& img, double x, double y, double s) {
  return img.at<cv::Vec3b>(static_cast<int>((11.0 - y) * s), static_cast<int>((x + 8.9) * s));
}
cv::Vec3b bgr(const style::Rgb& c) { return {c.b, c.g, c.r}; }

TEST(PngExport, DecodesToTheExpectedSizeWithVehiclesWhereTheyAre) {
  const VehicleMap map = test::sample_map();
  test::ScratchDir dir;
  export_png(dir.file("map.png"), map, {});  // 20 px/m by default
  const cv::Mat img = cv::imread(dir.file("map.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 538);  // ceil(26.9 m * 20)
  EXPECT_EQ(img.rows, 485);  // ceil(24.25 m * 20)
  for (const auto& v : map.vehicles) {
    SCOPED_TRACE(v.id);
    // A third of the length from the centre along the axis (the id is drawn at the centre):
    // inside. Half a metre beyond the end: outside.
    for (double along : {-v.length_m / 3.0, v.length_m / 3.0}) {
      const Eigen::Vector2d p = v.pose.transform({along, 0.0});
      EXPECT_EQ(at(img, p.x(), p.y(), 20.0), bgr(style::kVehicleFill)) << along;
    }
    for (double along : {-(v.length_m / 2 + 0.5), v.length_m / 2 + 0.5}) {
      const Eigen::Vector2d p = v.pose.transform({along, 0.0});
      EXPECT_NE(at(img, p.x(), p.y(), 20.0), bgr(style::kVehicleFill)) << along;
    }
    const Eigen::Vector2d side = v.pose.transform({0.0, v.width_m / 2 + 0.5});
    EXPECT_EQ(at(img, side.x(), side.y(), 20.0), bgr(style::kBackground));
  }
  // The trajectory runs along y = 0 from x = 0 to 15, then up x = 15.
  EXPECT_EQ(at(img, 7.5, 0.0, 20.0), bgr(style::kTrajectory));
  EXPECT_EQ(at(img, 15.0, 4.5, 20.0), bgr(style::kTrajectory));
  EXPECT_EQ(at(img, 7.5, 2.0, 20.0), bgr(style::kBackground));
}

TEST(PngExport, ResolutionIsChosenByTheCaller) {
  ExportOptions o;
  o.png_px_per_m = 50.0;
  const VehicleMap map = test::sample_map();
  const cv::Mat img = render_map_image(map, {}, o);
  EXPECT_EQ(img.cols, 1345);  // 26.9 * 50
  EXPECT_EQ(img.rows, 1213);  // ceil(24.25 * 50 = 1212.5)
  EXPECT_EQ(at(img, 10.0 + 4.5 / 3, 5.0, 50.0), bgr(style::kVehicleFill));
  o.png_px_per_m = 5.0;
  EXPECT_EQ(render_map_image(map, {}, o).cols, 135);  // ceil(134.5)
}

TEST(PngExport, ScanPointsArePainted) {
  ExportOptions o;
  o.png_px_per_m = 40.0;
  const cv::Mat img = render_map_image(test::sample_map(), {{-2.0, 6.0}}, o);
  EXPECT_EQ(at(img, -2.0, 6.0, 40.0), bgr(style::kScanPoints));
  EXPECT_EQ(at(img, -2.5, 6.0, 40.0), bgr(style::kBackground));
}

TEST(PngExport, RefusesImpossibleSizes) {
  ExportOptions o;
  o.png_px_per_m = 1000.0;  // 26,900 px wide
  EXPECT_THROW(render_map_image(test::sample_map(), {}, o), InputError);
  o.png_px_per_m = 0.0;
  EXPECT_THROW(render_map_image(test::sample_map(), {}, o), InputError);
}

TEST(PngExport, ExportIsAtomic) {
  const VehicleMap map = test::sample_map();
  test::expect_atomic_write_failures([&](const std::string& path) { export_png(path, map, {}); },
                                     "map.png");
}

}  // namespace
}  // namespace parkmap
