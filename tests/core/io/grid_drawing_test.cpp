// The occupancy grid under the vehicles of map.png and map.svg (core/io/grid_drawing.h): each
// cell in its colour where it is, the vehicles over it, the extent grown to hold it.
#include "core/io/grid_drawing.h"

#include <gtest/gtest.h>

#include "core/io/export_style.h"
#include "core/io/png_export.h"
#include "core/io/svg_export.h"
#include "tests/core/io/map_export_helpers.h"

namespace parkmap {
namespace {

namespace style = export_style;

cv::Vec3b bgr(const style::Rgb& c) { return {c.b, c.g, c.r}; }

// 0.5 m cells over x [-30, 20], y [-20, 20]: free, with an occupied column at x [-25, -24.5)
// and unknown cells at x >= 15.
std::shared_ptr<const GridMap> sample_grid() {
  auto g = std::make_shared<GridMap>();
  g->resolution_m = 0.5;
  g->origin_m = {-30.0, -20.0};
  g->image = cv::Mat(80, 100, CV_8UC1, cv::Scalar(GridMap::kFree));
  g->image.col(10).setTo(GridMap::kOccupied);
  g->image.colRange(90, 100).setTo(GridMap::kUnknown);
  return g;
}

TEST(GridDrawing, ThePngShowsEveryCellWhereItIsUnderTheVehicles) {
  ExportOptions o;  // 20 px/m, 3 m margin
  o.grid = sample_grid();
  const VehicleMap map = test::sample_map();
  const cv::Mat img = render_map_image(map, {}, o);
  // The extent holds the grid: x [-33, 23], y [-23, 23].
  ASSERT_EQ(img.cols, 56 * 20);
  ASSERT_EQ(img.rows, 46 * 20);
  const auto at = [&](double x, double y) {
    return img.at<cv::Vec3b>(static_cast<int>((23.0 - y) * 20), static_cast<int>((x + 33.0) * 20));
  };
  EXPECT_EQ(at(-24.75, 5.0), bgr(style::kGridOccupied));
  EXPECT_EQ(at(-24.98, 5.0), bgr(style::kGridOccupied));
  EXPECT_EQ(at(-25.02, 5.0), bgr(style::kGridFree));
  EXPECT_EQ(at(-24.48, 5.0), bgr(style::kGridFree));
  EXPECT_EQ(at(-20.0, 5.0), bgr(style::kGridFree));
  EXPECT_EQ(at(17.5, 10.0), bgr(style::kGridUnknown));
  EXPECT_EQ(at(-20.0, 19.98), bgr(style::kGridFree));
  EXPECT_EQ(at(-20.0, 20.02), bgr(style::kBackground));
  EXPECT_EQ(at(-31.0, 0.0), bgr(style::kBackground));
  EXPECT_EQ(at(11.5, 5.0), bgr(style::kVehicleFill)) << "vehicles are drawn over the grid";
  // Without the grid the same map has its own, smaller extent.
  EXPECT_LT(render_map_image(map, {}, ExportOptions{}).cols, img.cols);
}

TEST(GridDrawing, TheSvgEmbedsTheGridAsAnImageUnderTheVehicles) {
  ExportOptions o;  // 10 px/m
  o.grid = sample_grid();
  const std::string svg = map_to_svg(test::sample_map(), {}, o);
  const size_t image = svg.find(
      "<image id=\"grid\" x=\"30.00\" y=\"30.00\" width=\"500.00\" "
      "height=\"400.00\" preserveAspectRatio=\"none\"");
  ASSERT_NE(image, std::string::npos) << svg.substr(0, 1200);
  EXPECT_NE(svg.find("xlink:href=\"data:image/png;base64,iVBORw0KGgo", image), std::string::npos);
  EXPECT_LT(svg.find("id=\"background\""), image);
  EXPECT_LT(image, svg.find("id=\"vehicles\""));
  EXPECT_EQ(map_to_svg(test::sample_map(), {}, ExportOptions{}).find("id=\"grid\""),
            std::string::npos);
}

}  // namespace
}  // namespace parkmap
