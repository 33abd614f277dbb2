#include "widgets/scene/point_lod.h"

#include <gtest/gtest.h>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <QColor>
#include <cmath>
#include <random>

#include "widgets/scene/poly_builder.h"
#include "widgets/scene/scene_layer.h"

namespace parkmap {
namespace {

// n points uniform over [0, w] x [0, h], alpha rising with the index (the history's fade).
vtkSmartPointer<vtkPolyData> uniform_points(int n, double w, double h) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PolyBuilder b;
  for (int i = 0; i < n; ++i) {
    b.add_point({w * u(rng), h * u(rng)}, QColor(90, 90, 90, 1 + 254 * i / n), 0.0);
  }
  return b.build();
}

TEST(PointLod, WithinBudgetOrWithLinesNothingIsDecimated) {
  auto small = uniform_points(100, 10.0, 10.0);
  EXPECT_EQ(decimate_points(*small, 100).poly, nullptr);
  PolyBuilder b;
  for (int i = 0; i < 50; ++i) b.add_line({0.0, i}, {1.0, i}, QColor(0, 0, 0));
  auto lines = b.build();
  EXPECT_EQ(decimate_points(*lines, 10).poly, nullptr);
}

TEST(PointLod, UniformPointsFitTheBudgetAndCoverTheSameArea) {
  // 200k points over 100 m x 60 m, budget 20k: cells of about sqrt(6000 / 20000) = 0.548 m
  // (grown by 5 % steps until the occupied cells fit), every one occupied (~10 points each).
  auto poly = uniform_points(200000, 100.0, 60.0);
  const PointLod lod = decimate_points(*poly, 20000);
  ASSERT_NE(lod.poly, nullptr);
  const vtkIdType m = lod.poly->GetNumberOfPoints();
  EXPECT_LE(m, 20000);
  EXPECT_GT(m, 16000);
  EXPECT_EQ(lod.poly->GetNumberOfVerts(), m);
  EXPECT_GE(lod.cell_m, std::sqrt(6000.0 / 20000.0));
  EXPECT_LE(lod.cell_m, 1.2 * std::sqrt(6000.0 / 20000.0));
  double full[6], coarse[6];
  poly->GetBounds(full);
  lod.poly->GetBounds(coarse);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(coarse[k], full[k], 1.0) << k;
  // The newest point of each cell is kept: with ~10 points per cell the kept alphas are high.
  auto* colors = vtkUnsignedCharArray::SafeDownCast(lod.poly->GetPointData()->GetScalars());
  ASSERT_NE(colors, nullptr);
  double mean_alpha = 0.0;
  for (vtkIdType i = 0; i < m; ++i) mean_alpha += colors->GetTypedComponent(i, 3);
  mean_alpha /= static_cast<double>(m);
  EXPECT_GT(mean_alpha, 200.0);  // the mean of all points is 128
  EXPECT_EQ(colors->GetTypedComponent(0, 0), 90);
}

TEST(PointLod, ClusteredPointsKeepOnePerCellWithTheirCoordinates) {
  // 1000 scans of the same 4 surface points (a car park's walls seen again and again): one
  // kept point per surface point, exactly where it was.
  PolyBuilder b;
  const Eigen::Vector2d surface[4] = {{0.0, 0.0}, {10.0, 0.0}, {0.0, 10.0}, {10.0, 10.0}};
  for (int s = 0; s < 1000; ++s) {
    for (const auto& p : surface) b.add_point(p, QColor(90, 90, 90), 0.0);
  }
  auto poly = b.build();
  const PointLod lod = decimate_points(*poly, 100);
  ASSERT_NE(lod.poly, nullptr);
  ASSERT_EQ(lod.poly->GetNumberOfPoints(), 4);
  for (vtkIdType i = 0; i < 4; ++i) {
    double p[3];
    lod.poly->GetPoint(i, p);
    EXPECT_DOUBLE_EQ(p[0], surface[i].x());
    EXPECT_DOUBLE_EQ(p[1], surface[i].y());
  }
}

TEST(PointLod, SceneLayerDrawsTheCopyOnlyWhenCoarse) {
  SceneLayer layer(LayerId::kHistory);
  layer.set_lod_options({1000});
  layer.set_data(uniform_points(5000, 20.0, 20.0));
  ASSERT_NE(layer.lod().poly, nullptr);
  vtkMapper* full = layer.actor()->GetMapper();
  EXPECT_EQ(full->GetInput(), layer.data());
  layer.set_coarse(true);
  EXPECT_EQ(layer.actor()->GetMapper()->GetInput(), layer.lod().poly.Get());
  // New data while coarse: the copy is rebuilt and still drawn.
  layer.set_data(uniform_points(3000, 20.0, 20.0));
  EXPECT_EQ(layer.actor()->GetMapper()->GetInput(), layer.lod().poly.Get());
  layer.set_coarse(false);
  EXPECT_EQ(layer.actor()->GetMapper(), full);
  // A small layer has no copy and is drawn in full even while coarse.
  layer.set_data(uniform_points(10, 20.0, 20.0));
  layer.set_coarse(true);
  EXPECT_EQ(layer.lod().poly, nullptr);
  EXPECT_EQ(layer.actor()->GetMapper(), full);
}

}  // namespace
}  // namespace parkmap
