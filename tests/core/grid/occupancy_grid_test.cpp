// Known answers of the log-odds ray casting (core/grid/occupancy_grid.h): a scan of a square
// room from a known pose marks the walls occupied (within one cell), the inside free and the
// outside unknown; per scan a hit wins over a miss; far returns clear up to max range only.
#include "core/grid/occupancy_grid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

// The room: walls at x = +-kHalf, y = +-kHalf, in the middle of a row of 5 cm cells (a wall on a
// cell boundary would put its returns on either side by rounding).
constexpr double kHalf = 5.02;

// Where the beam from `from` along `a` meets the square room's walls.
Eigen::Vector2d wall_hit(const Eigen::Vector2d& from, double a) {
  const Eigen::Vector2d d(std::cos(a), std::sin(a));
  double t = HUGE_VAL;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) continue;
    t = std::min(t, ((d[k] > 0 ? kHalf : -kHalf) - from[k]) / d[k]);
  }
  return from + t * d;
}

std::vector<Eigen::Vector2d> room_scan(const Eigen::Vector2d& sensor, int beams) {
  std::vector<Eigen::Vector2d> returns;
  for (int i = 0; i < beams; ++i) returns.push_back(wall_hit(sensor, 2.0 * kPi * i / beams));
  return returns;
}

double distance_to_wall(const Eigen::Vector2d& p) {
  return std::min(std::abs(std::abs(p.x()) - kHalf), std::abs(std::abs(p.y()) - kHalf));
}

TEST(OccupancyGrid, ASquareRoomHasOccupiedWallsAFreeInsideAndAnUnknownOutside) {
  const GridOptions o;  // 5 cm cells
  OccupancyGrid grid(Eigen::Vector2d(-8, -8), Eigen::Vector2d(8, 8), o);
  const Eigen::Vector2d sensor(1.0, -0.5);
  // Five scans from the same pose: a cell is free after four misses (0.4 each: p < 0.196).
  for (int k = 0; k < 5; ++k) grid.add_scan(sensor, room_scan(sensor, 3600));
  const GridMap g = grid.classify();
  ASSERT_EQ(g.resolution_m, 0.05);

  int occupied = 0, free = 0, unknown = 0, wrong = 0;
  for (int row = 0; row < g.rows(); ++row) {
    for (int col = 0; col < g.cols(); ++col) {
      const Eigen::Vector2d c = g.centre(col, row);
      const uint8_t v = g.image.at<uint8_t>(row, col);
      const bool inside = std::abs(c.x()) < kHalf && std::abs(c.y()) < kHalf;
      const double d = distance_to_wall(c);
      if (v == GridMap::kOccupied) {
        ++occupied;
        // A wall cell: its centre within one cell of a wall.
        if (d > g.resolution_m) ++wrong;
      } else if (v == GridMap::kFree) {
        ++free;
        if (!inside) ++wrong;
      } else {
        ++unknown;
        // Unknown only outside or on the walls.
        if (inside && d > g.resolution_m) ++wrong;
      }
    }
  }
  EXPECT_EQ(wrong, 0);
  // The walls are 40 m long: about 800 cells, one wide.
  EXPECT_GE(occupied, 790);
  EXPECT_LE(occupied, 1700);
  EXPECT_GT(free, 0.9 * 100 / (0.05 * 0.05));
  // Every wall cell is hit: points along each wall (not the corners) are occupied.
  for (double s = -4.9; s <= 4.9; s += 0.05) {
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(kHalf, s), Eigen::Vector2d(-kHalf, s),
                                     Eigen::Vector2d(s, kHalf), Eigen::Vector2d(s, -kHalf)}) {
      EXPECT_EQ(g.at(p), GridMap::kOccupied) << p.transpose();
    }
  }
  // Beyond the walls nothing was seen.
  EXPECT_EQ(g.at({kHalf + 0.3, 0.0}), GridMap::kUnknown);
  EXPECT_EQ(g.at({0.0, -kHalf - 0.3}), GridMap::kUnknown);
  EXPECT_EQ(g.at({0.0, 0.0}), GridMap::kFree);
  // Cropped to the known cells plus one: the room and a cell or two around it.
  EXPECT_NEAR(g.width_m(), 2 * kHalf, 0.25);
  EXPECT_NEAR(g.height_m(), 2 * kHalf, 0.25);
  EXPECT_LE(g.origin_m.x(), -kHalf);
  EXPECT_GE(g.origin_m.x(), -kHalf - 0.11);
}

TEST(OccupancyGrid, OneScanAddsOneHitOrOneMissPerCellAndAHitWins) {
  GridOptions o;
  OccupancyGrid grid(Eigen::Vector2d(-1, -1), Eigen::Vector2d(5, 1), o);
  // The second beam passes through the cell the first one hit, and both through (1, 0).
  grid.add_scan({0.0, 0.0}, {Eigen::Vector2d(2.02, 0.02), Eigen::Vector2d(4.02, 0.02)});
  EXPECT_FLOAT_EQ(grid.log_odds({2.02, 0.02}), static_cast<float>(o.hit_log_odds));
  EXPECT_FLOAT_EQ(grid.log_odds({4.02, 0.02}), static_cast<float>(o.hit_log_odds));
  EXPECT_FLOAT_EQ(grid.log_odds({1.02, 0.02}), static_cast<float>(-o.miss_log_odds));
  EXPECT_FLOAT_EQ(grid.log_odds({3.02, 0.02}), static_cast<float>(-o.miss_log_odds));
  EXPECT_FLOAT_EQ(grid.log_odds({0.02, 0.02}), static_cast<float>(-o.miss_log_odds));
  EXPECT_FLOAT_EQ(grid.log_odds({2.02, 0.5}), 0.0f);
  // Clamped.
  for (int k = 0; k < 100; ++k) grid.add_scan({0.0, 0.0}, {Eigen::Vector2d(2.02, 0.02)});
  EXPECT_FLOAT_EQ(grid.log_odds({2.02, 0.02}), static_cast<float>(o.max_log_odds));
  EXPECT_FLOAT_EQ(grid.log_odds({1.02, 0.02}), static_cast<float>(-o.max_log_odds));
}

TEST(OccupancyGrid, AReturnBeyondMaxRangeClearsUpToItAndHitsNothing) {
  GridOptions o;
  o.max_range_m = 5.0;
  OccupancyGrid grid(Eigen::Vector2d(-1, -1), Eigen::Vector2d(12, 1), o);
  for (int k = 0; k < 5; ++k) grid.add_scan({0.0, 0.0}, {Eigen::Vector2d(10.02, 0.02)});
  EXPECT_LT(grid.log_odds({4.96, 0.02}), 0.0f);
  EXPECT_FLOAT_EQ(grid.log_odds({5.2, 0.02}), 0.0f);
  EXPECT_FLOAT_EQ(grid.log_odds({10.02, 0.02}), 0.0f);
  const GridMap g = grid.classify();
  EXPECT_EQ(g.at({4.9, 0.02}), GridMap::kFree);
  EXPECT_EQ(g.count(GridMap::kOccupied), 0);
}

TEST(OccupancyGrid, ABeamWithoutAReturnClearsUpToItsFreeEndIncluded) {
  const GridOptions o;
  OccupancyGrid grid(Eigen::Vector2d(-1, -1), Eigen::Vector2d(5, 1), o);
  grid.add_scan({0.0, 0.0}, {}, {Eigen::Vector2d(3.02, 0.02)});
  EXPECT_FLOAT_EQ(grid.log_odds({1.02, 0.02}), static_cast<float>(-o.miss_log_odds));
  EXPECT_FLOAT_EQ(grid.log_odds({3.02, 0.02}), static_cast<float>(-o.miss_log_odds));
  EXPECT_FLOAT_EQ(grid.log_odds({3.07, 0.02}), 0.0f);
}

TEST(OccupancyGrid, ALargeAreaGetsCoarserCellsAnchoredAtTheWorldOrigin) {
  const GridOptions o;
  const OccupancyGrid big(Eigen::Vector2d(-500, -500), Eigen::Vector2d(500, 500), o);
  // 1000 m at 5 cm is 4e8 cells; 0.4 m cells are 6.3e6 <= kMaxCells.
  EXPECT_DOUBLE_EQ(big.resolution_m(), 0.4);
  EXPECT_LE(int64_t(big.cols()) * big.rows(), OccupancyGrid::kMaxCells);
  const OccupancyGrid small(Eigen::Vector2d(-1.234, 0.51), Eigen::Vector2d(2, 3), o);
  EXPECT_DOUBLE_EQ(small.resolution_m(), 0.05);
  EXPECT_NEAR(small.origin_m().x(), -1.25, 1e-12);
  EXPECT_NEAR(small.origin_m().y(), 0.5, 1e-12);
}

TEST(OccupancyGrid, NothingSeenIsOneUnknownCell) {
  const OccupancyGrid grid(Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 3), GridOptions{});
  const GridMap g = grid.classify();
  EXPECT_EQ(g.cols(), 1);
  EXPECT_EQ(g.rows(), 1);
  EXPECT_EQ(g.count(GridMap::kUnknown), 1);
}

TEST(OccupancyGrid, InvalidOptionsAreRefused) {
  GridOptions o;
  o.free_probability = 0.7;
  EXPECT_THROW(OccupancyGrid(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), o),
               std::invalid_argument);
}

}  // namespace
}  // namespace parkmap
