// structure.csv's points: the steps' outlines placed by the trajectory, a cell apart.
#include "core/revisit/structure_points.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "core/io/structure_csv.h"
#include "tests/test_paths.h"

namespace parkmap {
namespace {

RefinementSteps one_step(int64_t scan, std::vector<SurfacePolyline> outline) {
  auto points = std::make_shared<ScanPoints>();
  points->outline = std::move(outline);
  RefinementStep s;
  s.scan = scan;
  s.scan_points = points;
  return {std::make_shared<const RefinementStep>(std::move(s))};
}

TEST(StructurePoints, SamplesTheOutlineAtTheStepsPose) {
  // A robot at (10.025, 5.025) facing +y (half a cell off the cell corners, so the samples
  // fall mid-cell): a 1 m wall from (2, 0) to (2, -1) in its frame runs from (10.025, 7.025) to
  // (11.025, 7.025) in the world, a lone return at (3, 3) lies at (7.025, 8.025).
  const Trajectory t = {{0.0, Pose2()}, {0.1, Pose2(10.025, 5.025, kPi / 2)}};
  const auto steps = one_step(1, {{{2.0, 0.0}, {2.0, -1.0}}, {{3.0, 3.0}}});
  const auto p = structure_points(steps, t, 0.05);
  // 21 samples along the 1 m edge (a cell apart, both ends) and the lone point.
  ASSERT_EQ(p.size(), 22u);
  EXPECT_NEAR(p.front().x(), 10.025, 1e-9);
  EXPECT_NEAR(p.front().y(), 7.025, 1e-9);
  EXPECT_NEAR(p[20].x(), 11.025, 1e-9);
  EXPECT_NEAR(p[20].y(), 7.025, 1e-9);
  EXPECT_NEAR(p.back().x(), 7.025, 1e-9);
  EXPECT_NEAR(p.back().y(), 8.025, 1e-9);
  // The same surface seen twice adds nothing; a step without points or out of range neither.
  RefinementSteps twice = steps;
  twice.push_back(steps.front());
  twice.push_back(one_step(7, {{{0.0, 0.0}}}).front());
  EXPECT_EQ(structure_points(twice, t, 0.05).size(), 22u);
}

TEST(StructureCsv, RoundTripsAndNamesBadLines) {
  const std::string path = test::binary_dir() + "/structure_points_test.csv";
  save_structure_csv(path, {{1.25, -3.5}, {0.001, 2.0}});
  const auto back = load_structure_csv(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_DOUBLE_EQ(back[0].x(), 1.25);
  EXPECT_DOUBLE_EQ(back[1].y(), 2.0);
  {
    std::ofstream out(path);
    out << "x_m,y_m\n1,2\nnope\n3,4\n";
  }
  ReadStats stats;
  EXPECT_EQ(load_structure_csv(path, &stats).size(), 2u);
  ASSERT_EQ(stats.skipped, 1);
  EXPECT_EQ(stats.diagnostics.front().line, 3);
  {
    std::ofstream out(path);
    out << "t_s,x_m\n";
  }
  EXPECT_THROW(load_structure_csv(path), InputError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace parkmap
