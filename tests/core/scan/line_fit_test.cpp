#include "core/scan/line_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/geometry/angle.h"

namespace parkmap {
namespace {

TEST(LineFit, RecoversADiagonalLineAndItsResiduals) {
  // Points on y = 2 + x tan(30 deg), 1 cm above or below (orthogonally) in the pattern
  // + - - + + - - +, which is uncorrelated with the position along the line.
  const double a = 30.0 * kPi / 180.0;
  const Eigen::Vector2d dir(std::cos(a), std::sin(a)), nrm(-std::sin(a), std::cos(a));
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 8; ++i)
    pts.push_back(Eigen::Vector2d(0, 2) + 0.2 * i * dir +
                  ((i % 4 == 0 || i % 4 == 3) ? 0.01 : -0.01) * nrm);
  const LineFit f = fit_line(pts);
  EXPECT_NEAR(std::abs(f.direction.dot(dir)), 1.0, 1e-9);
  EXPECT_NEAR(f.max_residual_m, 0.01, 1e-9);
  EXPECT_NEAR(f.rms_residual_m, 0.01, 1e-9);
  EXPECT_NEAR(nrm.dot(f.project({5.0, -3.0}) - Eigen::Vector2d(0, 2)), 0.0, 1e-9);
}

TEST(LineFit, VerticalLineIsExact) {
  std::vector<Eigen::Vector2d> pts{{3, -1}, {3, 0}, {3, 1}, {3, 2}};
  const LineFit f = fit_line(pts);
  EXPECT_NEAR(std::abs(f.direction.y()), 1.0, 1e-12);
  EXPECT_NEAR(f.centroid.x(), 3.0, 1e-12);
  EXPECT_NEAR(f.max_residual_m, 0.0, 1e-12);
}

TEST(ChordDeviation, FindsTheCornerOfAnL) {
  std::vector<Eigen::Vector2d> pts{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}};
  const ChordDeviation d = max_chord_deviation(pts, 0, 4);
  EXPECT_EQ(d.index, 2);
  EXPECT_NEAR(d.distance_m, std::sqrt(2.0), 1e-12);
  EXPECT_EQ(max_chord_deviation(pts, 0, 1).distance_m, 0.0);
}

}  // namespace
}  // namespace parkmap
