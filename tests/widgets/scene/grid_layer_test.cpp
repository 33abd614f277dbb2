// The occupancy grid's layer builder (widgets/scene/grid_layer.h): one point per occupied cell,
// at the cell's centre (row 0 is the top of the image, the grid's highest y).
#include "widgets/scene/grid_layer.h"

#include <gtest/gtest.h>

#include <vtkPolyData.h>

namespace parkmap {
namespace {

TEST(GridLayer, OneGreyPointPerOccupiedCellAtItsCentre) {
  GridMap g;
  g.resolution_m = 0.5;
  g.origin_m = Eigen::Vector2d(10.0, 20.0);
  g.image = cv::Mat(3, 4, CV_8UC1, cv::Scalar(GridMap::kUnknown));
  g.image.at<uint8_t>(0, 3) = GridMap::kOccupied;  // top right: centre (11.75, 21.25)
  g.image.at<uint8_t>(2, 0) = GridMap::kOccupied;  // bottom left: centre (10.25, 20.25)
  g.image.at<uint8_t>(1, 1) = GridMap::kFree;
  PolyBuilder b;
  add_grid(b, g, 0.25);
  ASSERT_EQ(b.vertex_count(), 2);
  const auto poly = b.build();
  double p[3];
  poly->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 11.75);
  EXPECT_DOUBLE_EQ(p[1], 21.25);
  EXPECT_DOUBLE_EQ(p[2], 0.25);
  poly->GetPoint(1, p);
  EXPECT_DOUBLE_EQ(p[0], 10.25);
  EXPECT_DOUBLE_EQ(p[1], 20.25);
}

}  // namespace
}  // namespace parkmap
