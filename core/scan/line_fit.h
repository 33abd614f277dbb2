#pragma once
// Total least-squares line fit (orthogonal regression) of 2D points: the refit step of the
// split-and-merge segmentation (paper section 3, stage 1.1).
#include <Eigen/Core>
#include <span>

namespace parkmap {

struct LineFit {
  Eigen::Vector2d centroid{0.0, 0.0};   // mean of the points
  Eigen::Vector2d direction{1.0, 0.0};  // unit vector along the line
  double max_residual_m = 0.0;          // largest orthogonal distance of a point to the line
  double rms_residual_m = 0.0;

  // Orthogonal projection of p onto the fitted line.
  Eigen::Vector2d project(const Eigen::Vector2d& p) const {
    return centroid + direction * direction.dot(p - centroid);
  }
};

// Fits the line minimising the sum of squared orthogonal distances. Needs at least 2 points
// (with fewer, direction stays (1, 0) and residuals 0). Pure function.
LineFit fit_line(std::span<const Eigen::Vector2d> points);

// Largest distance of points[first..last] (inclusive) to the chord points[first]-points[last],
// and the index where it occurs (`first` when the range has fewer than 3 points).
struct ChordDeviation {
  int index = 0;
  double distance_m = 0.0;
};
ChordDeviation max_chord_deviation(std::span<const Eigen::Vector2d> points, int first, int last);

}  // namespace parkmap
