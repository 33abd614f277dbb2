#pragma once
// A synthetic car park for FastSLAM tests: known vehicle poses along a closed drive, noisy
// odometry, and vehicle observations with known noise (no laser simulation: the SLAM core is
// tested on its own, independent of detection).
#include <cstdint>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/landmark/observation.h"
#include "core/scan/laser_scan.h"

namespace parkmap::test {

struct SyntheticOptions {
  int laps = 1;
  double step_m = 0.25;          // travel per scan
  double obs_sigma_xy_m = 0.10;  // observation noise actually applied
  double obs_sigma_theta_rad = 0.03;
  double detection_prob = 0.7;
  double view_range_m = 12.0;
  int phantom_every_steps = 0;     // a one-off spurious observation every this many scans
  double odom_scale_error = 0.01;  // systematic
  double odom_yaw_bias_rad_per_m = 0.0005;
  double odom_sigma_per_sqrt_m = 0.01;
  double odom_rot_sigma_per_sqrt_m = 0.002;
  uint64_t seed = 1;
};

struct SyntheticStep {
  double t_s = 0.0;
  Pose2 truth;     // true robot pose
  Pose2 odometry;  // cumulative dead-reckoned pose
  std::vector<LandmarkObservation> observations;
  std::vector<int> truth_index;  // per observation: vehicle index, -1 spurious
};

struct SyntheticWorld {
  std::vector<Pose2> vehicles;  // centre and axis (theta in (-pi/2, pi/2])
  std::vector<SyntheticStep> steps;
};

// A 40 x 16 m loop with rows of perpendicular cars outside and inside it, starting at the
// origin heading +x (the world frame is the first pose, as in the paper).
SyntheticWorld make_synthetic_world(const SyntheticOptions& options);

// A 181-beam scan over [-90, 90] deg with no returns (nothing occludes anything).
LaserScan empty_scan(double t_s);

// Observation noise matching the options (what the filter is told).
Eigen::Matrix3d observation_noise(const SyntheticOptions& options);

}  // namespace parkmap::test
