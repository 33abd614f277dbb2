#include "core/mapping/refinement_problem.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/geometry/angle.h"
#include "core/mapping/refinement_association.h"
#include "core/slam/motion_model.h"

namespace parkmap {
namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Huber's cost of a whitened residual norm (chi = sqrt(r' W r)), as the pose graph's.
double huber_cost(double chi, double k) { return chi <= k ? chi * chi : 2.0 * k * chi - k * k; }

}  // namespace

RefinementProblem::RefinementProblem(const RefinementSteps& steps, const SlamOptions& slam,
                                     const MappingOptions& o, std::vector<Pose2> poses,
                                     std::vector<Pose2> vehicles,
                                     const std::vector<LoopClosure>& closures,
                                     const LoopClosureOptions& loop,
                                     const std::vector<PosePrior>& priors,
                                     std::vector<double> lengths)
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
  std::erase_if(priors_,
                [&](const PosePrior& p) { return p.step < 0 || size_t(p.step) >= poses_.size(); });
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

void RefinementProblem::associate() {
  associations_.clear();
  associations_.reserve(observations_);
  for (size_t i = 0; i < steps_.size(); ++i) {
    const Pose2 sensor = poses_[i] * steps_[i]->sensor_in_robot;
    for (size_t k = 0; k < steps_[i]->observations.size(); ++k) {
      const int best_j = nearest_vehicle(sensor, steps_[i]->observations[k], vehicles_, lengths_,
                                         o_.refine_gate_chi2);
      if (best_j >= 0) associations_.push_back({static_cast<int>(i), static_cast<int>(k), best_j});
    }
  }
  cost_ = cost();
}

double RefinementProblem::comparable_cost() const {
  const double unassociated = static_cast<double>(observations_ - associations_.size());
  return cost_ + unassociated * huber_cost(std::sqrt(o_.refine_gate_chi2), o_.refine_huber);
}

std::vector<Pose2> RefinementProblem::motion_chain(bool fused) const {
  std::vector<Pose2> chain(poses_.size());
  chain[0] = poses_[0];
  for (size_t i = 1; i < poses_.size(); ++i) {
    const auto& scan = steps_[i]->scan_link;
    const bool with_scan = o_.refine_scan_links && scan.has_value();
    Pose2 step = motion_[i];
    if (with_scan && !linked(i)) {
      step = scan->delta;
    } else if (with_scan && fused) {
      const MotionEstimate link{scan->delta, scan->cov * link_scale_};
      step = fuse_motions({motion_[i], motion_cov_[i]}, link).delta;
    }
    chain[i] = chain[i - 1] * step;
  }
  return chain;
}

void RefinementProblem::restart_from(std::vector<Pose2> path, const Vec3& calibration) {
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

int RefinementProblem::solve() {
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

std::vector<MotionPair> RefinementProblem::motion_pairs() const {
  std::vector<MotionPair> pairs;
  if (!o_.refine_scan_links) return pairs;
  const Vec3 c = o_.refine_odometry_calibration ? calibration_ : Vec3::Zero();
  for (size_t i = 1; i < steps_.size(); ++i) {
    const auto& link = steps_[i]->scan_link;
    if (!link || !linked(i)) continue;
    Vec3 d = calibrated_motion(motion_[i], c) - Vec3(link->delta.x, link->delta.y, 0.0);
    d.z() = angle_diff(d.z(), link->delta.theta);
    pairs.push_back({d, motion_cov_[i], link->cov});
  }
  return pairs;
}

PoseGraph RefinementProblem::graph(std::vector<int>* closure_factors) const {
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
      g.add_motion(a, b, steps_[i]->scan_link->delta, steps_[i]->scan_link->cov * link_scale_,
                   o_.refine_huber);
  }
  // Closures and long links come from the same matcher as the links: the same factor.
  for (const LoopClosure& c : closures_) {
    const int k =
        g.add_motion(c.from, c.to, c.measured, c.covariance * closure_scale(), o_.refine_huber);
    if (closure_factors) closure_factors->push_back(k);
  }
  for (const Association& as : associations_) {
    const RefinementObservation& ob = observation(as);
    g.add_observation(as.step, as.vehicle, steps_[static_cast<size_t>(as.step)]->sensor_in_robot,
                      z_for(ob, static_cast<size_t>(as.vehicle)), ob.noise, o_.refine_huber);
  }
  return g;
}

}  // namespace parkmap
