#pragma once
// One pose graph under the path and the vehicle map, solved by Ceres (beyond the paper; issue
// 18). Nodes are robot poses and vehicle poses (x, y, theta; a vehicle's theta is an axis,
// compared modulo pi), plus an optional odometry calibration block; factors are
// - relative motions between two robot poses (wheel odometry, scan matching, loop closures),
//   each with its covariance, optionally corrected by the calibration and with a robust loss;
// - vehicle observations: a vehicle's pose seen from a robot pose's sensor, with its covariance
//   and a robust loss.
// Every factor's cost is its whitened squared residual r' C^-1 r (Huber: rho(chi^2) with the
// threshold on chi), so the total is in chi^2 units. The state is held here; solve() builds a
// Ceres problem from it, runs Levenberg-Marquardt with a sparse Cholesky factorisation and
// writes the result back. Frames: world frame throughout, observations in the sensor frame.
// Not thread-safe; solve() is deterministic (one thread).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/geometry/pose2.h"

namespace parkmap {

struct PoseGraphSolveOptions {
  int max_iterations = 50;           // Levenberg-Marquardt iterations at most
  double function_tolerance = 1e-8;  // relative cost change that ends the solve
};

struct PoseGraphSolveReport {
  double initial_cost = 0.0;  // chi^2 units (sum of the factors' robust costs)
  double final_cost = 0.0;
  int iterations = 0;   // successful steps taken
  bool usable = false;  // Ceres returned a usable solution (else the state is unchanged)
};

class PoseGraph {
 public:
  int add_pose(const Pose2& initial);     // returns the pose's node id
  int add_vehicle(const Pose2& initial);  // returns the vehicle's node id
  void fix_pose(int pose);                // held constant (e.g. the first: it anchors the frame)

  // `measured` is pose b in pose a's frame; `covariance` its (x, y, theta) covariance in that
  // frame, m^2 and rad^2, positive definite. huber <= 0: plain least squares. calibrated: the
  // measurement is wheel odometry and is corrected by the calibration block (see below).
  // Returns the factor's index for motion_chi2.
  int add_motion(int a, int b, const Pose2& measured, const Eigen::Matrix3d& covariance,
                 double huber = 0.0, bool calibrated = false);
  // The whitened squared residual r' C^-1 r of motion factor `index` at the current state.
  double motion_chi2(int index) const;
  // Vehicle `vehicle` seen from robot pose `pose` with its sensor at `sensor_in_robot`:
  // z = (x, y, axis) in the sensor frame, covariance positive definite.
  void add_observation(int pose, int vehicle, const Pose2& sensor_in_robot,
                       const Eigen::Vector3d& z, const Eigen::Matrix3d& covariance,
                       double huber = 0.0);

  // The odometry's calibration c = (translation scale error, rotation scale error, heading
  // drift in rad per metre): measured distance = true x (1 + c0), measured turn = true x
  // (1 + c1) + c2 x distance. Estimated with a zero-mean prior of these stds when enabled;
  // otherwise held at zero. Starts from `initial`.
  void enable_calibration(const Eigen::Vector3d& prior_sigmas,
                          const Eigen::Vector3d& initial = Eigen::Vector3d::Zero());
  Eigen::Vector3d calibration() const { return {calib_[0], calib_[1], calib_[2]}; }

  PoseGraphSolveReport solve(const PoseGraphSolveOptions& options);
  // The robust cost of the current state (chi^2 units), without solving.
  double cost() const;

  Pose2 pose(int id) const;
  Pose2 vehicle(int id) const;
  int poses() const { return static_cast<int>(poses_.size()); }
  int vehicles() const { return static_cast<int>(vehicles_.size()); }
  void set_pose(int id, const Pose2& p);
  void set_vehicle(int id, const Pose2& v);

 private:
  struct Motion {
    int a, b;
    Pose2 measured;
    Eigen::Matrix3d sqrt_info;  // upper Cholesky factor U of C^-1 (U'U = C^-1)
    double huber;
    bool calibrated;
  };
  struct Observation {
    int pose, vehicle;
    Pose2 sensor;
    Eigen::Vector3d z;
    Eigen::Matrix3d sqrt_info;
    double huber;
  };
  std::vector<std::array<double, 3>> poses_, vehicles_;
  std::vector<bool> fixed_;
  std::vector<Motion> motions_;
  std::vector<Observation> observations_;
  std::array<double, 3> calib_{0.0, 0.0, 0.0};
  bool calibrate_ = false;
  Eigen::Vector3d calib_sigmas_ = Eigen::Vector3d::Ones();
};

}  // namespace parkmap
