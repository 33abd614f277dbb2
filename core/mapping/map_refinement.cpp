#include "core/mapping/map_refinement.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <memory>

#include "core/geometry/angle.h"
#include "core/graph/pose_graph.h"
#include "core/slam/motion_model.h"

namespace parkmap {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Huber's cost of a whitened residual norm (chi = sqrt(r' W r)), as the pose graph's.
double huber_cost(double chi, double k) { return chi <= k ? chi * chi : 2.0 * k * chi - k * k; }

// Observation factor: where the vehicle appears from the step's sensor against the detection.
// The axis is compared modulo pi (a vehicle's axis has no direction).
Vec3 observation_residual(const Pose2& robot, const Pose2& sensor_in_robot, const Pose2& vehicle,
                          const Vec3& z) {
  const Pose2 local = (robot * sensor_in_robot).between(vehicle);
  return {local.x - z.x(), local.y - z.y(), axis_diff(local.theta, z.z())};
}

// An observation (step, index in the step) associated to a map vehicle. Its information is
// recomputed from the step's noise where it is needed: kept here it tripled the association's
// size, and there is one per observation of the log.
struct Association {
  int step = 0, observation = 0, vehicle = 0;
};

class Problem {
 public:
  Problem(const RefinementSteps& steps, const SlamOptions& slam, const MappingOptions& o,
          std::vector<Pose2> poses, std::vector<Pose2> vehicles,
          const std::vector<LoopClosure>& closures, const LoopClosureOptions& loop,
          const std::vector<PosePrior>& priors, std::vector<double> lengths = {})
      : steps_(steps),
        slam_(slam),
        o_(o),
        loop_(loop),
        poses_(std::move(poses)),
        vehicles_(std::move(vehicles)),
        closures_(closures),
        priors_(priors),
        lengths_(std::move(lengths)) {
    if (lengths_.size() != vehicles_.size()) lengths_.assign(vehicles_.size(), 0.0);
    std::erase_if(
        priors_, [&](const PosePrior& p) { return p.step < 0 || size_t(p.step) >= poses_.size(); });
    std::erase_if(closures_, [&](const LoopClosure& c) {
      return c.from < 0 || c.to <= c.from || static_cast<size_t>(c.to) >= poses_.size();
    });
    for (const auto& s : steps_) observations_ += s->observations.size();
    motion_cov_.resize(steps_.size());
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
      motion_cov_[i] = cov;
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
          const Vec3 r = observation_residual(poses_[i], steps_[i]->sensor_in_robot, vehicles_[j],
                                              z_for(ob, j));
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
  double cost() const { return graph().cost(); }

  // The cost of the current state made comparable between two states whose associations
  // differ: an observation left out costs what one at the gate would.
  double comparable_cost() const {
    const double unassociated = static_cast<double>(observations_ - associations_.size());
    return cost_ + unassociated * huber_cost(std::sqrt(o_.refine_gate_chi2), o_.refine_huber);
  }

  // The motion links composed from the first pose (zero motion residual: a dead-reckoned
  // path). fused: each step's odometry and scan link combined by their covariances (the better
  // dead reckoning where both exist: the odometry's drift is the link's noise); else the
  // odometry alone. Without odometry between two steps, their scan link (if any) is the better
  // dead reckoning than the filter's own motion.
  std::vector<Pose2> motion_chain(bool fused) const {
    std::vector<Pose2> chain(poses_.size());
    chain[0] = poses_[0];
    for (size_t i = 1; i < poses_.size(); ++i) {
      const auto& scan = steps_[i]->scan_link;
      const bool with_scan = o_.refine_scan_links && scan.has_value();
      Pose2 step = motion_[i];
      if (with_scan && !linked(i))
        step = scan->delta;
      else if (with_scan && fused)
        step = fuse_motions({motion_[i], motion_cov_[i]}, *scan).delta;
      chain[i] = chain[i - 1] * step;
    }
    return chain;
  }

  // Moves the poses onto `path` and each associated vehicle to the mean of its current
  // observations seen from there (axes averaged as doubled angles); unassociated vehicles stay.
  // The calibration starts from `calibration`.
  void restart_from(std::vector<Pose2> path, const Vec3& calibration) {
    struct Mean {
      double x = 0.0, y = 0.0, c = 0.0, s = 0.0;
      int n = 0;
    };
    std::vector<Mean> means(vehicles_.size());
    for (const Association& a : associations_) {
      const Vec3 z = z_for(observation(a), static_cast<size_t>(a.vehicle));
      const Pose2 w = path[static_cast<size_t>(a.step)] *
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
    poses_ = std::move(path);
    calibration_ = calibration;
  }

  // Solves the pose graph of the current associations (the first pose anchors the frame) by
  // at most refine_iterations Levenberg-Marquardt steps; returns the steps taken.
  // Closures inconsistent with the rest after the solve are dropped and the graph solved again
  // (at most a few rounds).
  int solve() {
    int iterations = 0;
    for (int round = 0; round < 4; ++round) {
      std::vector<int> closure_factors;
      PoseGraph g = graph(&closure_factors);
      PoseGraphSolveOptions so;
      so.max_iterations = o_.refine_iterations;
      const PoseGraphSolveReport report = g.solve(so);
      if (!report.usable) break;
      for (size_t i = 0; i < poses_.size(); ++i) poses_[i] = g.pose(static_cast<int>(i));
      for (size_t j = 0; j < vehicles_.size(); ++j) vehicles_[j] = g.vehicle(static_cast<int>(j));
      calibration_ = g.calibration();
      cost_ = report.final_cost;
      iterations += report.iterations;
      const size_t before = closures_.size();
      std::vector<LoopClosure> kept;
      for (size_t k = 0; k < closures_.size(); ++k) {
        if (g.motion_chi2(closure_factors[k]) <= loop_.max_chi2) kept.push_back(closures_[k]);
      }
      closures_ = std::move(kept);
      dropped_ += static_cast<int>(before - closures_.size());
      if (closures_.size() == before) break;
    }
    return iterations;
  }

 private:
  // The factors of the current state: the motion links (odometry, or the laser-only random
  // walk), the scan-matching links (robust: a wrong match is one outlier among many links), and
  // every associated observation (robust against wrong associations).
  PoseGraph graph(std::vector<int>* closure_factors = nullptr) const {
    PoseGraph g;
    for (const Pose2& p : poses_) g.add_pose(p);
    if (priors_.empty()) {
      g.fix_pose(0);
    } else {
      // A saved map's frame (issue 20): its priors anchor the path, the first pose included.
      const int origin = g.add_pose(Pose2());
      g.fix_pose(origin);
      for (const PosePrior& p : priors_)
        g.add_motion(origin, p.step, p.pose, p.covariance, o_.refine_huber);
    }
    for (const Pose2& v : vehicles_) g.add_vehicle(v);
    // The calibration's prior: zero, within a few per cent (held at zero when off).
    if (o_.refine_odometry_calibration) g.enable_calibration(Vec3(0.05, 0.05, 0.01), calibration_);
    for (size_t i = 1; i < steps_.size(); ++i) {
      const int a = static_cast<int>(i) - 1, b = static_cast<int>(i);
      g.add_motion(a, b, motion_[i], motion_cov_[i], 0.0, linked(i));
      if (o_.refine_scan_links && steps_[i]->scan_link)
        g.add_motion(a, b, steps_[i]->scan_link->delta, steps_[i]->scan_link->cov, o_.refine_huber);
    }
    for (const LoopClosure& c : closures_) {
      const int k = g.add_motion(c.from, c.to, c.measured, c.covariance, o_.refine_huber);
      if (closure_factors) closure_factors->push_back(k);
    }
    for (const Association& as : associations_) {
      const RefinementObservation& ob = observation(as);
      g.add_observation(as.step, as.vehicle, steps_[static_cast<size_t>(as.step)]->sensor_in_robot,
                        z_for(ob, static_cast<size_t>(as.vehicle)), ob.noise, o_.refine_huber);
    }
    return g;
  }

 public:
  const std::vector<Pose2>& poses() const { return poses_; }
  const std::vector<Pose2>& vehicles() const { return vehicles_; }
  int associated() const { return static_cast<int>(associations_.size()); }
  const Vec3& calibration() const { return calibration_; }
  const std::vector<LoopClosure>& closures() const { return closures_; }
  int closures_dropped() const { return dropped_; }
  double current_cost() const { return cost_; }

 private:
  bool linked(size_t i) const {
    return steps_[i]->linked && steps_[i]->odometry && steps_[i - 1]->odometry;
  }
  // The observation's pose as seen for vehicle j: re-centred with j's measured length.
  Vec3 z_for(const RefinementObservation& ob, size_t j) const {
    return j < lengths_.size() ? recentred(ob, lengths_[j]) : ob.z;
  }
  const RefinementObservation& observation(const Association& a) const {
    return steps_[static_cast<size_t>(a.step)]->observations[static_cast<size_t>(a.observation)];
  }

  const RefinementSteps& steps_;
  const SlamOptions& slam_;
  const MappingOptions& o_;
  const LoopClosureOptions& loop_;
  std::vector<Pose2> poses_;
  std::vector<Pose2> vehicles_;
  std::vector<LoopClosure> closures_;
  std::vector<PosePrior> priors_;
  std::vector<double> lengths_;  // per vehicle, its measured length (<= 0: unknown)
  int dropped_ = 0;
  std::vector<Pose2> motion_;
  std::vector<Mat3> motion_cov_;
  std::vector<Association> associations_;
  size_t observations_ = 0;  // of all steps
  Vec3 calibration_ = Vec3::Zero();
  double cost_ = 0.0;  // cost() of the current state
};

// The motion factors alone, solved from the two dead-reckoned paths (the odometry's, and the
// odometry fused with the scan links); the fused start's solution is kept when its cost is
// lower by more than mapping.refine_fused_start_margin of the other's. From a path far off (a
// drifting odometry over a long run) Levenberg-Marquardt stops short of the optimum: on intel
// with a drift of 0.01 rad/m the odometry's start ended 11 % costlier and 0.37 m ATE off, the
// fused one's 0.04 m. Where the two end within the margin the odometry's is kept: on
// freiburg-campus with an exact odometry the fused start ended 0.4 % cheaper and 2.6 m off it
// (the scan links' noise outdoors is more than their covariance says). *fused tells which won.
std::unique_ptr<Problem> solve_motion_only(
    const RefinementSteps& steps, const std::vector<Pose2>& initial_poses, const SlamOptions& slam,
    const MappingOptions& options, const std::vector<LoopClosure>& closures,
    const LoopClosureOptions& loop, const std::vector<PosePrior>& priors, bool* fused = nullptr) {
  auto solve_from = [&](bool from_fused) {
    auto p = std::make_unique<Problem>(steps, slam, options, initial_poses, std::vector<Pose2>{},
                                       closures, loop, priors);
    p->restart_from(p->motion_chain(from_fused), Vec3::Zero());
    p->solve();
    return p;
  };
  std::unique_ptr<Problem> best = solve_from(false);
  if (fused) *fused = false;
  if (!options.refine_scan_links) return best;  // without links the two paths are one
  std::unique_ptr<Problem> other = solve_from(true);
  if (other->current_cost() < best->current_cost() * (1.0 - options.refine_fused_start_margin)) {
    best = std::move(other);
    if (fused) *fused = true;
  }
  return best;
}

}  // namespace

std::vector<Pose2> motion_only_path(const RefinementSteps& steps,
                                    const std::vector<Pose2>& initial_poses,
                                    const SlamOptions& slam, const MappingOptions& options,
                                    const std::vector<LoopClosure>& closures,
                                    const LoopClosureOptions& loop, bool* fused_start,
                                    const std::vector<PosePrior>& priors) {
  if (fused_start) *fused_start = false;
  if (steps.size() < 2 || steps.size() != initial_poses.size()) return initial_poses;
  return solve_motion_only(steps, initial_poses, slam, options, closures, loop, priors, fused_start)
      ->poses();
}

MapRefinement refine_map(const RefinementSteps& steps, const std::vector<Pose2>& initial_poses,
                         const std::vector<Pose2>& initial_vehicles, const SlamOptions& slam,
                         const MappingOptions& options, const std::vector<LoopClosure>& closures,
                         const LoopClosureOptions& loop, std::optional<bool> fused_start,
                         const std::vector<PosePrior>& priors,
                         const std::vector<double>& vehicle_lengths) {
  MapRefinement out;
  out.step_poses = initial_poses;
  out.vehicles = initial_vehicles;
  out.steps = static_cast<int>(steps.size());
  for (size_t i = 0; i < steps.size(); ++i) {
    out.observations += static_cast<int>(steps[i]->observations.size());
    if (i > 0 && steps[i]->scan_link && options.refine_scan_links) ++out.scan_links;
  }
  if (steps.size() < 2 || steps.size() != initial_poses.size() || options.refine_passes <= 0)
    return out;
  if (initial_vehicles.empty()) {
    // Nothing but the motion factors: without scan links and closures their solution is the
    // dead-reckoned path.
    if (options.refine_from_odometry) {
      bool fused = false;
      const auto p =
          solve_motion_only(steps, initial_poses, slam, options, closures, loop, priors, &fused);
      out.fused_start = fused;
      out.step_poses = p->poses();
      out.closures = p->closures();
      out.closures_dropped = p->closures_dropped();
      out.started_from_odometry = true;
    }
    return out;
  }
  // The second start: the dead-reckoned path whose motion-only solution won
  // (solve_motion_only), from which the vehicles are placed.
  if (options.refine_from_odometry && !fused_start) {
    bool fused = false;
    solve_motion_only(steps, initial_poses, slam, options, closures, loop, priors, &fused);
    fused_start = fused;
  }
  out.fused_start = fused_start.value_or(false);
  auto solve = [&](bool from_odometry, int* iterations, double* cost_before) {
    auto problem = std::make_unique<Problem>(steps, slam, options, initial_poses, initial_vehicles,
                                             closures, loop, priors, vehicle_lengths);
    if (from_odometry) {
      problem->associate();  // with the filter's path, to place the vehicles from the new one
      problem->restart_from(problem->motion_chain(*fused_start), Vec3::Zero());
    }
    for (int pass = 0; pass < options.refine_passes; ++pass) {
      problem->associate();
      if (pass == 0) *cost_before = problem->current_cost();
      *iterations += problem->solve();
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
  out.closures = problem.closures();
  out.closures_dropped = problem.closures_dropped();
  return out;
}

}  // namespace parkmap
