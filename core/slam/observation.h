#pragma once
// What FastSLAM is given per landmark observed in a scan. Sensor frame of that scan.
#include <Eigen/Core>

namespace parkmap {

struct LandmarkObservation {
  // Vehicle: (x, y, theta) of its centre and long axis (theta modulo pi). Point: (x, y, unused).
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  // Noise covariance of z (top-left dim x dim block used), sensor frame.
  Eigen::Matrix3d noise = Eigen::Matrix3d::Identity();
  // Vehicles: normalised support (eq. 1); tree trunks: the fitted diameter in m. The landmark
  // keeps the largest seen.
  double support = 0.0;
  bool may_create = true;  // false: only updates an existing landmark (a rescued one, 4.1)
  int source = -1;         // index of the hypothesis in Detection::hypotheses, for reports
};

}  // namespace parkmap
