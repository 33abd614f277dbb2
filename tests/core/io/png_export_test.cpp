#include "core/io/png_export.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/io/diagnostic.h"
#include "core/io/export_style.h"
#include "core/io/map_extent.h"
#include "tests/core/io/map_export_helpers.h"
#include "tests/core/io/png_export_colours.h"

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

TEST(PngExport, TreesAreDiscsOfTheTreeColourWhereTheyAre) {
  const VehicleMap map = test::sample_tree_map();
  test::ScratchDir dir;
  export_png(dir.file("map.png"), map, {});  // 20 px/m
  const cv::Mat img = cv::imread(dir.file("map.png"), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  // Extent x [-9.05, 16.1] (25.15 m), y [-5.05, 10.6] (15.65 m): about 503 x 313 px.
  EXPECT_NEAR(img.cols, 503, 1);
  EXPECT_NEAR(img.rows, 313, 1);
  const PixelMapping px{map_extent(map, {}, 3.0), 20.0};
  auto pixel = [&](const Eigen::Vector2d& w) {
    const Eigen::Vector2d p = px.to_px(w);
    return img.at<cv::Vec3b>(static_cast<int>(p.y()), static_cast<int>(p.x()));
  };
  for (const MapTree& t : map.trees) {
    SCOPED_TRACE(t.id);
    // The projected centre is tree-coloured (tree 4, 0.1 m, is drawn at the 2 px minimum
    // radius: its centre blends fill and outline). One metre away on every side: background.
    EXPECT_TRUE(test::is_tree_colour(pixel(t.position))) << pixel(t.position);
    for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0),
                                     Eigen::Vector2d(0, 1), Eigen::Vector2d(0, -1)}) {
      EXPECT_EQ(pixel(t.position + d), bgr(style::kBackground)) << d.transpose();
    }
  }
  // Tree 1 (0.6 m, 6 px) and tree 7 (1.2 m, 12 px) are filled with kTreeFill inside: 0.15 and
  // 0.4 m from the centre; 0.8 m from tree 7's centre is outside. The outline between is darker
  // than the fill (closer to kTreeStroke).
  EXPECT_EQ(pixel(map.trees[0].position), bgr(style::kTreeFill));
  EXPECT_EQ(pixel(map.trees[0].position + Eigen::Vector2d(0.15, 0.0)), bgr(style::kTreeFill));
  const Eigen::Vector2d c7 = map.trees[2].position;
  EXPECT_EQ(pixel(c7), bgr(style::kTreeFill));
  EXPECT_EQ(pixel(c7 + Eigen::Vector2d(0.4, 0.0)), bgr(style::kTreeFill));
  EXPECT_EQ(pixel(c7 + Eigen::Vector2d(0.0, -0.4)), bgr(style::kTreeFill));
  EXPECT_EQ(pixel(c7 + Eigen::Vector2d(0.8, 0.0)), bgr(style::kBackground));
  int darkest = 255;
  for (double r = 0.45; r <= 0.75; r += 0.01) {
    darkest = std::min(darkest, int(pixel(c7 + Eigen::Vector2d(r, 0.0))[1]));  // green channel
  }
  EXPECT_LT(darkest, (style::kTreeFill.g + style::kTreeStroke.g) / 2);
  // Tree colours nowhere else: every tree-coloured pixel lies within radius + 2 px of a
  // centre, and their number is about the discs' area.
  int tree_pixels = 0, strays = 0;
  std::ostringstream where;
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      if (!test::is_tree_colour(img.at<cv::Vec3b>(v, u))) continue;
      ++tree_pixels;
      bool near = false;
      for (const MapTree& t : map.trees) {
        const double r = std::max(2.0, 10.0 * t.diameter_m) + 2.0;
        near |= (px.to_px(t.position) - Eigen::Vector2d(u + 0.5, v + 0.5)).squaredNorm() <= r * r;
      }
      if (!near && strays++ < 5) where << " (" << u << ", " << v << ") " << img.at<cv::Vec3b>(v, u);
    }
  }
  EXPECT_EQ(strays, 0) << where.str();
  EXPECT_GE(tree_pixels, kPi * (5 * 5 + 1 * 1 + 11 * 11));
  EXPECT_LE(tree_pixels, kPi * (8 * 8 + 4 * 4 + 14 * 14));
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
