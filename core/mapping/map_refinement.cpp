#include "core/mapping/map_refinement.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/geometry/angle.h"
#include "core/mapping/chain_schur_solver.h"
#include "core/slam/motion_model.h"

namespace parkmap {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

Pose2 plus(const Pose2& p, const Vec3& d) { return {p.x + d.x(), p.y + d.y(), p.theta + d.z()}; }

// Odometry factor: the relative motion between two steps against the odometry's, the latter
// corrected by the odometry's calibration c = (translation scale error, rotation scale error,
// heading drift in rad per metre): measured distance = true x (1 + c0), measured turn =
// true x (1 + c1) + c2 x distance. Those are the systematic errors of wheel odometry (a wheel
// radius, a track width, a misaligned wheel) that the filter's random-walk model cannot
// represent: over a lap they are metres, not the model's decimetres.
Vec3 motion_residual(const Pose2& a, const Pose2& b, const Pose2& measured, const Vec3& c) {
  const Pose2 d = a.between(b);
  const double s = 1.0 + c(0);
  const double turn = (measured.theta - c(2) * std::hypot(measured.x, measured.y)) / (1.0 + c(1));
  return {d.x - measured.x / s, d.y - measured.y / s, angle_diff(d.theta, turn)};
}

// Observation factor: where the vehicle appears from the step's sensor against the detection.
// The axis is compared modulo pi (a vehicle's axis has no direction).
Vec3 observation_residual(const Pose2& robot, const Pose2& sensor_in_robot, const Pose2& vehicle,
                          const Vec3& z) {
  const Pose2 local = (robot * sensor_in_robot).between(vehicle);
  return {local.x - z.x(), local.y - z.y(), axis_diff(local.theta, z.z())};
}

// One factor linearised: residual r and its Jacobians over the two 3-blocks it touches
// (central differences: the residuals are smooth away from the angle wrap, which the
// residuals' own wrapping handles).
struct Linearised {
  Vec3 r;
  Mat3 ja, jb;
  Mat3 jc = Mat3::Zero();  // over the odometry calibration (motion factors only)
};

// Central differences of f(e) at e = 0 over the three components of a perturbation e.
template <class F>
Mat3 numeric_jacobian(F f) {
  constexpr double kStep = 1e-6;
  Mat3 j;
  for (int k = 0; k < 3; ++k) {
    Vec3 e = Vec3::Zero();
    e(k) = kStep;
    j.col(k) = (f(e) - f(-e)) / (2.0 * kStep);
  }
  return j;
}

template <class F>
Linearised linearise(const Pose2& a, const Pose2& b, F residual) {
  Linearised l;
  l.r = residual(a, b);
  l.ja = numeric_jacobian([&](const Vec3& e) { return residual(plus(a, e), b); });
  l.jb = numeric_jacobian([&](const Vec3& e) { return residual(a, plus(b, e)); });
  return l;
}

// Huber weight of a whitened residual norm (chi = sqrt(r' W r)).
double huber_weight(double chi, double k) { return chi <= k ? 1.0 : k / chi; }
double huber_cost(double chi, double k) { return chi <= k ? chi * chi : 2.0 * k * chi - k * k; }

// An observation (step, index in the step) associated to a map vehicle. Its information is
// recomputed from the step's noise where it is needed: kept here it tripled the association's
// size, and there is one per observation of the log.
struct Association {
  int step = 0, observation = 0, vehicle = 0;
};

class Problem {
 public:
  Problem(const RefinementSteps& steps, const SlamOptions& slam, const MappingOptions& o,
          std::vector<Pose2> poses, std::vector<Pose2> vehicles)
      : steps_(steps),
        slam_(slam),
        o_(o),
        poses_(std::move(poses)),
        vehicles_(std::move(vehicles)) {
    for (const auto& s : steps_) observations_ += s->observations.size();
    motion_info_.resize(steps_.size());
    motion_.resize(steps_.size());
    for (size_t i = 1; i < steps_.size(); ++i) {
      Mat3 cov;
      if (linked(i)) {
        motion_[i] = steps_[i - 1]->odometry->between(*steps_[i]->odometry);
        cov = odometry_motion_prior(Pose2(), motion_[i], slam_).cov;
      } else {
        // No odometry between the two: the laser-only random walk over the scans between them,
        // centred on the filter's own relative motion.
        motion_[i] = poses_[i - 1].between(poses_[i]);
        const double n =
            static_cast<double>(std::max<int64_t>(1, steps_[i]->scan - steps_[i - 1]->scan));
        cov = random_walk_prior(Pose2(), slam_).cov * n;
      }
      // A floor keeps a standstill's zero-variance motion invertible (1 mm, 0.1 mrad).
      cov += Vec3(1e-6, 1e-6, 1e-8).asDiagonal();
      motion_info_[i] = cov.inverse();
    }
  }

  // Data association against the current vehicles: the nearest in the Mahalanobis sense of
  // the observation noise, within the gate.
  void associate() {
    associations_.clear();
    associations_.reserve(observations_);
    for (size_t i = 0; i < steps_.size(); ++i) {
      const Pose2 sensor = poses_[i] * steps_[i]->sensor_in_robot;
      for (size_t k = 0; k < steps_[i]->observations.size(); ++k) {
        const RefinementObservation& ob = steps_[i]->observations[k];
        const Mat3 info = ob.noise.inverse();
        const Eigen::Vector2d w = sensor.transform(ob.z.head<2>());
        double best = o_.refine_gate_chi2;
        int best_j = -1;
        for (size_t j = 0; j < vehicles_.size(); ++j) {
          if ((vehicles_[j].translation() - w).squaredNorm() > 9.0) continue;  // 3 m
          const Vec3 r =
              observation_residual(poses_[i], steps_[i]->sensor_in_robot, vehicles_[j], ob.z);
          const double d2 = r.dot(info * r);
          if (d2 < best) best = d2, best_j = static_cast<int>(j);
        }
        if (best_j >= 0)
          associations_.push_back({static_cast<int>(i), static_cast<int>(k), best_j});
      }
    }
    cost_ = cost();
  }

  // The robust cost with the current associations (kept in cost_ after each change).
  double cost() const {
    double c = 0.0;
    for (size_t i = 1; i < steps_.size(); ++i) {
      const Vec3 r = motion_residual(poses_[i - 1], poses_[i], motion_[i], calibration(i));
      c += r.dot(motion_info_[i] * r);
    }
    c += calibration_.dot(calibration_information() * calibration_);
    for (const Association& a : associations_) {
      const Vec3 r = observation_residual(poses_[a.step], steps_[a.step]->sensor_in_robot,
                                          vehicles_[a.vehicle], observation(a).z);
      c += huber_cost(std::sqrt(r.dot(information(a) * r)), o_.refine_huber);
    }
    return c;
  }

  // The cost of the current state made comparable between two states whose associations
  // differ: an observation left out costs what one at the gate would.
  double comparable_cost() const {
    const double unassociated = static_cast<double>(observations_ - associations_.size());
    return cost_ + unassociated * huber_cost(std::sqrt(o_.refine_gate_chi2), o_.refine_huber);
  }

  // Moves the poses onto the motion links composed from the first pose (zero motion
  // residual: the dead-reckoned path) and each associated vehicle to the mean of its current
  // observations seen from there (axes averaged as doubled angles). Unassociated vehicles stay.
  void restart_from_motion_chain() {
    std::vector<Pose2> chain(poses_.size());
    chain[0] = poses_[0];
    for (size_t i = 1; i < poses_.size(); ++i) chain[i] = chain[i - 1] * motion_[i];
    struct Mean {
      double x = 0.0, y = 0.0, c = 0.0, s = 0.0;
      int n = 0;
    };
    std::vector<Mean> means(vehicles_.size());
    for (const Association& a : associations_) {
      const Vec3& z = observation(a).z;
      const Pose2 w = chain[static_cast<size_t>(a.step)] *
                      steps_[static_cast<size_t>(a.step)]->sensor_in_robot *
                      Pose2(z.x(), z.y(), z.z());
      Mean& m = means[static_cast<size_t>(a.vehicle)];
      m.x += w.x;
      m.y += w.y;
      m.c += std::cos(2.0 * w.theta);
      m.s += std::sin(2.0 * w.theta);
      ++m.n;
    }
    for (size_t j = 0; j < vehicles_.size(); ++j) {
      const Mean& m = means[j];
      if (m.n > 0) vehicles_[j] = Pose2(m.x / m.n, m.y / m.n, 0.5 * std::atan2(m.s, m.c));
    }
    poses_ = std::move(chain);
    calibration_ = Vec3::Zero();
  }

  // One Gauss-Newton step over all poses (but the first, which anchors the frame) and vehicles;
  // false (and nothing changed) when the step would raise the cost (the linearisation no longer
  // holds: the pass has converged or the association changed too much).
  bool iterate() {
    const std::vector<Pose2> poses = poses_, vehicles = vehicles_;
    if (!step()) return false;
    const double after = cost();
    if (after <= cost_) {
      cost_ = after;
      return true;
    }
    poses_ = poses;
    vehicles_ = vehicles;
    return false;
  }

 private:
  bool step() {
    const int np = static_cast<int>(poses_.size()), nv = static_cast<int>(vehicles_.size());
    // Blocks as numbered here: pose i, vehicle np + j, the odometry calibration np + nv. The
    // first pose anchors the frame and is not a variable: the solver's blocks are these minus
    // one (the poses 1 .. np-1 form its chain; the vehicles and the calibration its dense part).
    ChainSchurSolver solver(np - 1, nv + 1);
    const auto var = [](int block) { return block - 1; };  // the solver's block; -1: the anchor
    // A factor over blocks (index, Jacobian): J' W r into g, J' W J into H's lower triangle.
    auto add = [&](std::initializer_list<std::pair<int, const Mat3*>> blocks, const Vec3& r,
                   const Mat3& w) {
      for (const auto& [bu, ju] : blocks) {
        if (var(bu) < 0) continue;
        const Mat3 wju = w * *ju;
        solver.add_gradient(var(bu), wju.transpose() * r);
        for (const auto& [bv, jv] : blocks)
          if (var(bv) >= 0 && bv <= bu)
            solver.add_hessian(var(bu), var(bv), ju->transpose() * w * *jv);
      }
    };
    const int calibration_block = np + nv;
    for (int i = 1; i < np; ++i) {
      const size_t k = static_cast<size_t>(i);
      const Pose2 m = motion_[k];
      const Vec3 c = calibration(k);
      Linearised l = linearise(poses_[k - 1], poses_[k], [&](const Pose2& a, const Pose2& b) {
        return motion_residual(a, b, m, c);
      });
      if (linked(k) && o_.refine_odometry_calibration) {
        l.jc = numeric_jacobian(
            [&](const Vec3& e) { return motion_residual(poses_[k - 1], poses_[k], m, c + e); });
        add({{i - 1, &l.ja}, {i, &l.jb}, {calibration_block, &l.jc}}, l.r, motion_info_[k]);
      } else {
        add({{i - 1, &l.ja}, {i, &l.jb}}, l.r, motion_info_[k]);
      }
    }
    for (const Association& a : associations_) {
      const Pose2& s = steps_[static_cast<size_t>(a.step)]->sensor_in_robot;
      const Vec3& z = observation(a).z;
      const Linearised l = linearise(
          poses_[static_cast<size_t>(a.step)], vehicles_[static_cast<size_t>(a.vehicle)],
          [&](const Pose2& p, const Pose2& v) { return observation_residual(p, s, v, z); });
      const Mat3 info = information(a);
      const double w = huber_weight(std::sqrt(l.r.dot(info * l.r)), o_.refine_huber);
      add({{a.step, &l.ja}, {np + a.vehicle, &l.jb}}, l.r, w * info);
    }
    // Every vehicle needs some observation; a weak prior keeps an unobserved one in place.
    for (int j = 0; j < nv; ++j)
      solver.add_hessian(var(np + j), var(np + j), 1e-6 * Mat3::Identity());
    // The calibration's prior: zero, within a few per cent (or held at zero when off).
    solver.add_hessian(var(calibration_block), var(calibration_block), calibration_information());
    solver.add_gradient(var(calibration_block), calibration_information() * calibration_);
    Eigen::VectorXd dx;
    if (!solver.solve(dx)) return false;
    for (int i = 1; i < np; ++i)
      poses_[static_cast<size_t>(i)] =
          plus(poses_[static_cast<size_t>(i)], dx.segment<3>(3 * var(i)));
    for (int j = 0; j < nv; ++j) {
      Pose2& v = vehicles_[static_cast<size_t>(j)];
      v = plus(v, dx.segment<3>(3 * var(np + j)));
    }
    calibration_ += dx.segment<3>(3 * var(calibration_block));
    return true;
  }

 public:
  const std::vector<Pose2>& poses() const { return poses_; }
  const std::vector<Pose2>& vehicles() const { return vehicles_; }
  int associated() const { return static_cast<int>(associations_.size()); }
  const Vec3& calibration() const { return calibration_; }
  double current_cost() const { return cost_; }

 private:
  bool linked(size_t i) const {
    return steps_[i]->linked && steps_[i]->odometry && steps_[i - 1]->odometry;
  }
  // The calibration applies to odometry links only (a random-walk link has no odometry).
  Vec3 calibration(size_t i) const { return linked(i) ? calibration_ : Vec3::Zero(); }
  Mat3 calibration_information() const {
    // Off: the block is in no factor, so it stays exactly zero.
    if (!o_.refine_odometry_calibration) return Mat3::Identity();
    return Vec3(1.0 / (0.05 * 0.05), 1.0 / (0.05 * 0.05), 1.0 / (0.01 * 0.01)).asDiagonal();
  }

  const RefinementObservation& observation(const Association& a) const {
    return steps_[static_cast<size_t>(a.step)]->observations[static_cast<size_t>(a.observation)];
  }
  Mat3 information(const Association& a) const { return observation(a).noise.inverse(); }

  const RefinementSteps& steps_;
  const SlamOptions& slam_;
  const MappingOptions& o_;
  std::vector<Pose2> poses_;
  std::vector<Pose2> vehicles_;
  std::vector<Pose2> motion_;
  std::vector<Mat3> motion_info_;
  std::vector<Association> associations_;
  size_t observations_ = 0;  // of all steps
  Vec3 calibration_ = Vec3::Zero();
  double cost_ = 0.0;  // cost() of the current state
};

}  // namespace

MapRefinement refine_map(const RefinementSteps& steps, const std::vector<Pose2>& initial_poses,
                         const std::vector<Pose2>& initial_vehicles, const SlamOptions& slam,
                         const MappingOptions& options) {
  MapRefinement out;
  out.step_poses = initial_poses;
  out.vehicles = initial_vehicles;
  out.steps = static_cast<int>(steps.size());
  for (const auto& s : steps) out.observations += static_cast<int>(s->observations.size());
  if (steps.size() < 2 || steps.size() != initial_poses.size() || options.refine_passes <= 0)
    return out;
  if (initial_vehicles.empty()) {
    // Nothing but the motion links: their solution is the dead-reckoned path.
    if (options.refine_from_odometry) {
      Problem chain(steps, slam, options, initial_poses, initial_vehicles);
      chain.restart_from_motion_chain();
      out.step_poses = chain.poses();
      out.started_from_odometry = true;
    }
    return out;
  }
  auto solve = [&](bool from_odometry, int* iterations, double* cost_before) {
    auto problem = std::make_unique<Problem>(steps, slam, options, initial_poses, initial_vehicles);
    if (from_odometry) {
      problem->associate();  // with the filter's path, to place the vehicles from the new one
      problem->restart_from_motion_chain();
    }
    for (int pass = 0; pass < options.refine_passes; ++pass) {
      problem->associate();
      if (pass == 0) *cost_before = problem->current_cost();
      for (int it = 0; it < options.refine_iterations && problem->iterate(); ++it) ++*iterations;
    }
    return problem;
  };
  std::unique_ptr<Problem> best = solve(false, &out.iterations, &out.cost_before);
  if (options.refine_from_odometry) {
    int iterations = 0;
    double cost_before = 0.0;
    std::unique_ptr<Problem> other = solve(true, &iterations, &cost_before);
    out.cost_from_filter = best->comparable_cost();
    out.cost_from_odometry = other->comparable_cost();
    // Ties go to the dead-reckoned start: where the vehicles cannot tell the two paths apart
    // (the costs within refine_start_margin of each other), the odometry's is kept.
    if (out.cost_from_odometry < out.cost_from_filter * (1.0 + options.refine_start_margin)) {
      best = std::move(other);
      out.iterations = iterations;
      out.cost_before = cost_before;
      out.started_from_odometry = true;
    }
  }
  Problem& problem = *best;
  out.cost_after = problem.current_cost();
  out.associated = problem.associated();
  out.step_poses = problem.poses();
  out.odometry_scale_error = problem.calibration()(0);
  out.odometry_rotation_scale_error = problem.calibration()(1);
  out.odometry_heading_drift_rad_per_m = problem.calibration()(2);
  out.vehicles = problem.vehicles();
  for (Pose2& v : out.vehicles) v.theta = normalize_axis(v.theta);
  return out;
}

}  // namespace parkmap
