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
  // Vehicles: what fixed the centre (vehicle_slam_observation.h). The detector puts it half the
  // box size behind the seen sides; anchor_x = +1 / -1: the seen short side is the box's +x / -x
  // end (0: none seen), anchor_y likewise for the long side. A size not measured is the model's;
  // a landmark that knows its own size (from measured views) moves the centre accordingly
  // (vehicle_size.h), so views of one car from either end agree.
  int anchor_x = 0;
  int anchor_y = 0;
  double length_m = 0.0;  // the box size (measured, a lower bound, or the model's)
  double width_m = 0.0;
  // Measured up to a true far end (pose_refinement.h); else the model's size, or a longer lower
  // bound where the far end was not seen, and the centre half of it behind the seen end.
  bool length_measured = false;
  bool width_measured = false;
  // Noise of z once re-centred with the landmark's length (zero: same as `noise`).
  Eigen::Matrix3d noise_sized = Eigen::Matrix3d::Zero();
  // slam.use_landmark_size: the filter re-centres the view with the landmark's size. Without
  // it the sizes above only feed the landmark's measured size, for the map (issue 19).
  bool recentre = false;
  bool may_create = true;  // false: only updates an existing landmark (a rescued one, 4.1)
  int source = -1;         // index of the hypothesis in Detection::hypotheses, for reports
};

}  // namespace parkmap
