#pragma once
// One tree trunk extracted from a scan (tree_extractor.h). Sensor frame of the scan (x forward,
// y left), metres and radians.
#include <Eigen/Core>

namespace parkmap {

struct TreeTrunk {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // the fitted circle's centre
  double diameter_m = 0.0;
  double range_m = 0.0;  // of the centre
  double bearing_rad = 0.0;
  Eigen::Matrix2d cov = Eigen::Matrix2d::Identity();  // observation noise of the centre
  double fit_rms_m = 0.0;                             // RMS distance of the returns from the circle
  int first_beam = 0;                                 // the returns on the trunk, inclusive
  int last_beam = 0;
};

}  // namespace parkmap
