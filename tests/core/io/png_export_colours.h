#pragma once
// Header-only, for the PNG export tests of the core and CLI groups: whether a decoded pixel is
// one of the colours a tree disc leaves (export_style: kTreeFill, kTreeStroke, and their
// antialiased blends with each other and with the background).
#include <Eigen/Dense>
#include <opencv2/core/mat.hpp>

#include "core/io/export_style.h"

namespace parkmap::test {

// c = background + a (fill - background) + b (stroke - background) with a, b >= 0, a + b <= 1
// (the triangle of the three colours), within `tolerance` per channel, and not the background.
inline bool is_tree_colour(const cv::Vec3b& bgr, double tolerance = 3.0) {
  namespace style = export_style;
  auto rgb = [](const style::Rgb& c) { return Eigen::Vector3d(c.r, c.g, c.b); };
  const Eigen::Vector3d bg = rgb(style::kBackground);
  Eigen::Matrix<double, 3, 2> m;
  m.col(0) = rgb(style::kTreeFill) - bg;
  m.col(1) = rgb(style::kTreeStroke) - bg;
  const Eigen::Vector3d c(bgr[2], bgr[1], bgr[0]);
  const Eigen::Vector2d ab = m.colPivHouseholderQr().solve(c - bg);
  const double residual = (m * ab - (c - bg)).cwiseAbs().maxCoeff();
  return residual <= tolerance && ab.minCoeff() >= -0.03 && ab.sum() <= 1.03 && ab.sum() >= 0.05;
}

}  // namespace parkmap::test
