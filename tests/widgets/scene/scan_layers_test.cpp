#include "widgets/scene/scan_layers.h"

#include <gtest/gtest.h>

#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "widgets/palette.h"

namespace parkmap {
namespace {

// Alpha of every point of a built history, in build order (oldest scan first).
std::vector<int> alphas(const ScanHistory& h) {
  PolyBuilder b;
  h.build(b, 0.0);
  const auto poly = b.build();
  auto* colors = vtkUnsignedCharArray::SafeDownCast(poly->GetPointData()->GetScalars());
  std::vector<int> out;
  for (vtkIdType i = 0; colors && i < colors->GetNumberOfTuples(); ++i) {
    out.push_back(colors->GetTypedComponent(i, 3));
  }
  return out;
}

TEST(ScanHistory, KeepsTheLastScansAndFadesThemWithAge) {
  ScanHistory h(10);
  for (int i = 0; i < 15; ++i) h.add(i, {Eigen::Vector2d(i, 0.0)});
  EXPECT_EQ(h.size(), 10);  // scans 5..14
  const auto a = alphas(h);
  ASSERT_EQ(a.size(), 10u);
  // Newest opaque; alpha = 1 - 0.85 * age / capacity: scan 5 (age 9) -> 0.235.
  EXPECT_EQ(a.back(), 255);
  EXPECT_NEAR(a.front(), 255.0 * (1.0 - 0.85 * 9 / 10), 1.0);
  for (size_t i = 1; i < a.size(); ++i) EXPECT_GT(a[i], a[i - 1]) << i;
  // The colour is the palette's past-scan grey.
  PolyBuilder b;
  h.build(b, 0.0);
  const auto poly = b.build();
  auto* colors = vtkUnsignedCharArray::SafeDownCast(poly->GetPointData()->GetScalars());
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetTypedComponent(0, 0), palette::history_points().red());
}

TEST(ScanHistory, SeekingBackRestartsAndTheFloorIsFifteenPercent) {
  ScanHistory h(4);
  h.add(10, {{0.0, 0.0}});
  h.add(11, {{1.0, 0.0}});
  h.add(5, {{2.0, 0.0}});  // backwards: the old scans are not the past of this one
  EXPECT_EQ(h.size(), 1);
  ScanHistory sparse(4);
  sparse.add(0, {{0.0, 0.0}});
  sparse.add(100, {{1.0, 0.0}});  // 100 scans later: faded to the floor, not gone
  const auto a = alphas(sparse);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_NEAR(a.front(), 0.15 * 255.0, 1.0);
}

}  // namespace
}  // namespace parkmap
