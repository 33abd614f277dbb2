#include "core/graph/pose_graph.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <cmath>

namespace parkmap {
namespace {

// Wraps to (-pi, pi] and, for axes, to (-pi/2, pi/2]: through atan2 so that it differentiates
// (ceres::Jet) and is smooth everywhere but at the wrap itself.
template <class T>
T wrap_angle(const T& a) {
  using std::atan2, std::cos, std::sin;
  return atan2(sin(a), cos(a));
}
template <class T>
T wrap_axis(const T& a) {
  using std::atan2, std::cos, std::sin;
  return T(0.5) * atan2(sin(T(2.0) * a), cos(T(2.0) * a));
}

Eigen::Matrix3d sqrt_information(const Eigen::Matrix3d& covariance) {
  const Eigen::Matrix3d info = covariance.inverse();
  return info.llt().matrixU();  // U'U = info, so |U r|^2 = r' info r
}

// r = U e: the residual whitened by the upper Cholesky factor of its information.
template <class T>
void whiten(const Eigen::Matrix3d& u, const T* e, T* r) {
  for (int i = 0; i < 3; ++i) r[i] = T(u(i, 0)) * e[0] + T(u(i, 1)) * e[1] + T(u(i, 2)) * e[2];
}

// Relative motion: pose b in pose a's frame against the measurement, which the calibration c
// corrects (distance / (1 + c0), turn without the drift c2 x distance, / (1 + c1)).
struct MotionResidual {
  Pose2 m;
  Eigen::Matrix3d u;

  template <class T>
  void raw(const T* a, const T* b, const T* c, T* r) const {
    using std::cos, std::sin;
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T ca = cos(a[2]), sa = sin(a[2]);
    const T s = T(1.0) + c[0];
    const T turn = (T(m.theta) - c[2] * std::hypot(m.x, m.y)) / (T(1.0) + c[1]);
    r[0] = ca * dx + sa * dy - T(m.x) / s;
    r[1] = -sa * dx + ca * dy - T(m.y) / s;
    r[2] = wrap_angle(b[2] - a[2] - turn);
  }
};

struct PlainMotion : MotionResidual {
  template <class T>
  bool operator()(const T* a, const T* b, T* r) const {
    const T zero[3] = {T(0.0), T(0.0), T(0.0)};
    T e[3];
    raw(a, b, zero, e);
    whiten(u, e, r);
    return true;
  }
};

struct CalibratedMotion : MotionResidual {
  template <class T>
  bool operator()(const T* a, const T* b, const T* c, T* r) const {
    T e[3];
    raw(a, b, c, e);
    whiten(u, e, r);
    return true;
  }
};

// Vehicle observation: the vehicle in the frame of the robot's sensor against z (axis mod pi).
struct ObservationResidual {
  Pose2 s;  // sensor in robot
  Eigen::Vector3d z;
  Eigen::Matrix3d u;

  template <class T>
  bool operator()(const T* robot, const T* v, T* r) const {
    using std::cos, std::sin;
    const T cr = cos(robot[2]), sr = sin(robot[2]);
    const T sx = robot[0] + cr * s.x - sr * s.y;
    const T sy = robot[1] + sr * s.x + cr * s.y;
    const T st = robot[2] + s.theta;
    const T cs = cos(st), ss = sin(st);
    const T dx = v[0] - sx, dy = v[1] - sy;
    const T e[3] = {cs * dx + ss * dy - z.x(), -ss * dx + cs * dy - z.y(),
                    wrap_axis(v[2] - st - z.z())};
    whiten(u, e, r);
    return true;
  }
};

struct CalibrationPrior {
  Eigen::Vector3d inv_sigma;
  template <class T>
  bool operator()(const T* c, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = c[i] * T(inv_sigma(i));
    return true;
  }
};

// Huber's rho on a whitened squared norm, as Ceres's HuberLoss (threshold k on chi).
double robust(double chi2, double k) {
  if (k <= 0.0 || chi2 <= k * k) return chi2;
  return 2.0 * k * std::sqrt(chi2) - k * k;
}

ceres::LossFunction* loss(double huber) {
  return huber > 0.0 ? new ceres::HuberLoss(huber) : nullptr;
}

std::array<double, 3> state(const Pose2& p) { return {p.x, p.y, p.theta}; }

}  // namespace

int PoseGraph::add_pose(const Pose2& initial) {
  poses_.push_back(state(initial));
  fixed_.push_back(false);
  return static_cast<int>(poses_.size()) - 1;
}

int PoseGraph::add_vehicle(const Pose2& initial) {
  vehicles_.push_back(state(initial));
  return static_cast<int>(vehicles_.size()) - 1;
}

void PoseGraph::fix_pose(int pose) { fixed_[static_cast<size_t>(pose)] = true; }

int PoseGraph::add_motion(int a, int b, const Pose2& measured, const Eigen::Matrix3d& covariance,
                          double huber, bool calibrated) {
  motions_.push_back({a, b, measured, sqrt_information(covariance), huber, calibrated});
  return static_cast<int>(motions_.size()) - 1;
}

double PoseGraph::motion_chi2(int index) const {
  const Motion& m = motions_[static_cast<size_t>(index)];
  const double zero[3] = {0.0, 0.0, 0.0};
  const double* c = m.calibrated && calibrate_ ? calib_.data() : zero;
  double r[3];
  CalibratedMotion{{m.measured, m.sqrt_info}}(poses_[static_cast<size_t>(m.a)].data(),
                                              poses_[static_cast<size_t>(m.b)].data(), c, r);
  return r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
}

void PoseGraph::add_observation(int pose, int vehicle, const Pose2& sensor_in_robot,
                                const Eigen::Vector3d& z, const Eigen::Matrix3d& covariance,
                                double huber) {
  observations_.push_back({pose, vehicle, sensor_in_robot, z, sqrt_information(covariance), huber});
}

void PoseGraph::enable_calibration(const Eigen::Vector3d& prior_sigmas,
                                   const Eigen::Vector3d& initial) {
  calibrate_ = true;
  calib_ = {initial(0), initial(1), initial(2)};
  calib_sigmas_ = prior_sigmas;
}

Pose2 PoseGraph::pose(int id) const {
  const auto& p = poses_[static_cast<size_t>(id)];
  return {p[0], p[1], p[2]};
}
Pose2 PoseGraph::vehicle(int id) const {
  const auto& v = vehicles_[static_cast<size_t>(id)];
  return {v[0], v[1], v[2]};
}
void PoseGraph::set_pose(int id, const Pose2& p) { poses_[static_cast<size_t>(id)] = state(p); }
void PoseGraph::set_vehicle(int id, const Pose2& v) {
  vehicles_[static_cast<size_t>(id)] = state(v);
}

double PoseGraph::cost() const {
  double total = 0.0;
  double r[3];
  for (size_t k = 0; k < motions_.size(); ++k)
    total += robust(motion_chi2(static_cast<int>(k)), motions_[k].huber);
  for (const Observation& o : observations_) {
    ObservationResidual{o.sensor, o.z, o.sqrt_info}(
        poses_[static_cast<size_t>(o.pose)].data(),
        vehicles_[static_cast<size_t>(o.vehicle)].data(), r);
    total += robust(r[0] * r[0] + r[1] * r[1] + r[2] * r[2], o.huber);
  }
  if (calibrate_) {
    for (int i = 0; i < 3; ++i)
      total += std::pow(calib_[static_cast<size_t>(i)] / calib_sigmas_(i), 2);
  }
  return total;
}

PoseGraphSolveReport PoseGraph::solve(const PoseGraphSolveOptions& options) {
  PoseGraphSolveReport report;
  report.initial_cost = report.final_cost = cost();
  if (motions_.empty() && observations_.empty()) {
    report.usable = true;
    return report;
  }
  const auto poses = poses_;
  const auto vehicles = vehicles_;
  const auto calib = calib_;
  ceres::Problem problem;
  for (const Motion& m : motions_) {
    double* a = poses_[static_cast<size_t>(m.a)].data();
    double* b = poses_[static_cast<size_t>(m.b)].data();
    if (m.calibrated && calibrate_) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CalibratedMotion, 3, 3, 3, 3>(
                                   new CalibratedMotion{{m.measured, m.sqrt_info}}),
                               loss(m.huber), a, b, calib_.data());
    } else {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PlainMotion, 3, 3, 3>(
                                   new PlainMotion{{m.measured, m.sqrt_info}}),
                               loss(m.huber), a, b);
    }
  }
  for (const Observation& o : observations_) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ObservationResidual, 3, 3, 3>(
                                 new ObservationResidual{o.sensor, o.z, o.sqrt_info}),
                             loss(o.huber), poses_[static_cast<size_t>(o.pose)].data(),
                             vehicles_[static_cast<size_t>(o.vehicle)].data());
  }
  if (calibrate_ && problem.HasParameterBlock(calib_.data())) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<CalibrationPrior, 3, 3>(
                                 new CalibrationPrior{calib_sigmas_.cwiseInverse()}),
                             nullptr, calib_.data());
  }
  for (size_t i = 0; i < poses_.size(); ++i) {
    if (fixed_[i] && problem.HasParameterBlock(poses_[i].data()))
      problem.SetParameterBlockConstant(poses_[i].data());
  }

  ceres::Solver::Options o;
  o.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  // CXSparse's Cholesky, neither SuiteSparse's nor Eigen's: CHOLMOD's supernodal factorisation
  // calls a BLAS that may thread and sum in a varying order (two runs of one log differed), and
  // Eigen's, compiled into libceres, frees what our Eigen allocated under AddressSanitizer
  // (Eigen aligns its own allocations there, libceres's copy does not).
  o.sparse_linear_algebra_library_type = ceres::CX_SPARSE;
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = options.function_tolerance;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  report.usable = summary.IsSolutionUsable();
  if (!report.usable) {
    poses_ = poses;
    vehicles_ = vehicles;
    calib_ = calib;
    return report;
  }
  report.iterations = summary.num_successful_steps;
  report.final_cost = cost();
  return report;
}

}  // namespace parkmap
