#include "widgets/scene/poly_builder.h"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

namespace parkmap {
namespace {

TEST(PolyBuilder, BuildsPointsLinesAndRgbaColours) {
  PolyBuilder b;
  b.add_point({1.0, 2.0}, QColor(10, 20, 30, 40), 0.5);
  b.add_box(OrientedBox{Pose2(0.0, 0.0, 0.0), 4.0, 2.0}, QColor(255, 0, 0));
  b.add_arrow(Pose2(1.0, 1.0, 0.0), 2.0, QColor(0, 0, 255));
  const auto poly = b.build();
  EXPECT_EQ(poly->GetNumberOfVerts(), 1);
  EXPECT_EQ(poly->GetNumberOfLines(), 3);  // box + two arrow strokes
  EXPECT_EQ(poly->GetNumberOfPoints(), 1 + 4 + 3 + 2);
  double p[3];
  poly->GetPoint(0, p);
  EXPECT_DOUBLE_EQ(p[0], 1.0);
  EXPECT_DOUBLE_EQ(p[2], 0.5);
  auto* colors = vtkUnsignedCharArray::SafeDownCast(poly->GetPointData()->GetScalars());
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetNumberOfComponents(), 4);
  EXPECT_EQ(colors->GetTypedComponent(0, 3), 40);
  EXPECT_EQ(colors->GetTypedComponent(1, 0), 255);
  // A box corner: (+L/2, -W/2).
  poly->GetPoint(1, p);
  EXPECT_DOUBLE_EQ(p[0], 2.0);
  EXPECT_DOUBLE_EQ(p[1], -1.0);
}

TEST(PolyBuilder, EllipseFollowsTheCovarianceAxes) {
  PolyBuilder b;
  Eigen::Matrix2d cov;
  cov << 4.0, 0.0, 0.0, 1.0;  // sigma 2 along x, 1 along y
  b.add_ellipse({10.0, 0.0}, cov, 2.0, QColor(0, 0, 0), 0.0, 40);
  const auto poly = b.build();
  double xmax = -1e9, ymax = -1e9;
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    double p[3];
    poly->GetPoint(i, p);
    xmax = std::max(xmax, p[0] - 10.0);
    ymax = std::max(ymax, p[1]);
  }
  EXPECT_NEAR(xmax, 4.0, 1e-9);  // 2 sigma
  EXPECT_NEAR(ymax, 2.0, 0.01);
}

}  // namespace
}  // namespace parkmap
