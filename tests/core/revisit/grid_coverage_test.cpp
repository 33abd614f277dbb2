#include "core/revisit/grid_coverage.h"

#include <gtest/gtest.h>

#include "tests/core/revisit/revisit_grids.h"

namespace parkmap {
namespace {

using test::fill_rect;
using test::make_grid;

TEST(FootprintView, CountsTheCellsInsideTheShrunkBox) {
  // 20 x 10 m at 0.1 m; free on x < 0, unknown beyond.
  GridMap g = make_grid(0.1, {-10.0, -5.0}, 200, 100);
  fill_rect(g, {-10.0, -5.0}, {0.0, 5.0}, GridMap::kFree);
  const OrientedBox box{Pose2(-5.0, 0.0, 0.0), 4.4, 1.8};
  const FootprintView v = footprint_view(g, box, 0.2);
  // (4.4 - 0.4) x (1.8 - 0.4) m at 0.1 m: 40 x 14 samples, all free.
  EXPECT_EQ(v.cells(), 40 * 14);
  EXPECT_EQ(v.free, 40 * 14);
  EXPECT_DOUBLE_EQ(v.free_fraction(), 1.0);
  // Straddling x = 0: half free.
  const FootprintView half = footprint_view(g, {Pose2(0.0, 0.0, 0.0), 4.4, 1.8}, 0.2);
  EXPECT_NEAR(half.free_fraction(), 0.5, 0.03);
  EXPECT_EQ(half.occupied, 0);
  // Outside the grid: all unknown.
  const FootprintView out = footprint_view(g, {Pose2(30.0, 0.0, 1.0), 4.4, 1.8}, 0.2);
  EXPECT_EQ(out.unknown, out.cells());
  EXPECT_EQ(out.free_fraction(), 0.0);
}

TEST(StructureAgreement, AWallFoundAgainAgreesAndOneOnFreeFloorDisagrees) {
  GridMap a = make_grid(0.1, {0.0, 0.0}, 100, 50, GridMap::kFree);
  fill_rect(a, {0.0, 4.0}, {10.0, 4.2}, GridMap::kOccupied);  // a wall along y = 4, 2 cells
  // b: the same wall 0.2 m off (within the 0.3 m tolerance), floor free.
  GridMap b = make_grid(0.1, {0.0, 0.0}, 100, 50, GridMap::kFree);
  fill_rect(b, {0.0, 4.2}, {10.0, 4.4}, GridMap::kOccupied);
  const StructureAgreement same = structure_agreement(a, b, 0.3);
  EXPECT_EQ(same.compared, 200);
  EXPECT_EQ(same.disagree, 0);
  // c: no wall at all, all free: every wall cell of a disagrees.
  const GridMap c = make_grid(0.1, {0.0, 0.0}, 100, 50, GridMap::kFree);
  EXPECT_DOUBLE_EQ(structure_agreement(a, c, 0.3).disagreement(), 1.0);
  // Near a point: only the wall cells within the radius count (x in [2, 4] of the wall).
  const StructureAgreement near = structure_agreement_near(a, c, 0.3, {3.0, 4.1}, 1.0);
  EXPECT_EQ(near.compared, 40);
  EXPECT_EQ(near.disagree, 40);
  EXPECT_EQ(structure_agreement_near(a, c, 0.3, {3.0, 0.0}, 1.0).compared, 0);
  // d: never saw the wall's place: nothing to compare.
  GridMap d = make_grid(0.1, {0.0, 0.0}, 100, 50, GridMap::kFree);
  fill_rect(d, {0.0, 3.0}, {10.0, 5.0}, GridMap::kUnknown);
  EXPECT_EQ(structure_agreement(a, d, 0.3).compared, 0);
}

}  // namespace
}  // namespace parkmap
