#include "core/mapping/map_refinement.h"

#include <memory>

#include "core/geometry/angle.h"
#include "core/mapping/link_noise_scale.h"
#include "core/mapping/refinement_problem.h"

namespace parkmap {
namespace {

using Vec3 = Eigen::Vector3d;

// The motion factors alone, solved from the two dead-reckoned paths (the odometry's, and the
// odometry fused with the scan links); the fused start's solution is kept when its cost is
// lower by more than mapping.refine_fused_start_margin of the other's. From a path far off (a
// drifting odometry over a long run) Levenberg-Marquardt stops short of the optimum: on intel
// with a drift of 0.01 rad/m the odometry's start ended 11 % costlier and 0.37 m ATE off, the
// fused one's 0.04 m. Where the two end within the margin the odometry's is kept: on
// freiburg-campus with an exact odometry the fused start ended 0.4 % cheaper and 2.6 m off it
// (the scan links' noise outdoors is more than their covariance says). *fused tells which won.
std::unique_ptr<RefinementProblem> solve_motion_only(
    const RefinementSteps& steps, const std::vector<Pose2>& initial_poses, const SlamOptions& slam,
    const MappingOptions& options, const std::vector<LoopClosure>& closures,
    const LoopClosureOptions& loop, const std::vector<PosePrior>& priors, bool* fused = nullptr,
    double given_link_scale = 0.0) {
  // > 0: a scale measured before, taken as it is; 0: measured here. (A double, not an optional:
  // GCC 12 warns a copied std::optional<double> "may be used uninitialized".)
  const bool given = given_link_scale > 0.0;
  auto solve_from = [&](bool from_fused, double link_scale) {
    auto p = std::make_unique<RefinementProblem>(steps, slam, options, initial_poses,
                                                 std::vector<Pose2>{}, closures, loop, priors);
    p->set_link_scale(link_scale);
    p->restart_from(p->motion_chain(from_fused), Vec3::Zero());
    p->solve();
    return p;
  };
  // A scale measured before for the same steps is taken as it is: the measuring below ends in
  // the solve from the odometry's path with its result, so this is the same solution.
  std::unique_ptr<RefinementProblem> best =
      solve_from(false, options.refine_scan_links && given ? given_link_scale : 1.0);
  if (fused) *fused = false;
  if (!options.refine_scan_links) return best;  // without links the two paths are one
  // The links' noise measured against the calibrated odometry (link_noise_scale.h); measured
  // again once the calibration has been solved with the widened links.
  if (!given && options.refine_link_noise_max_scale > 1.0) {
    double k = 1.0;
    for (int round = 0; round < 2; ++round) {
      k = link_noise_scale(best->motion_pairs(), options.refine_link_noise_max_scale,
                           options.refine_link_noise_quantile);
      if (k == best->link_scale()) break;
      best = solve_from(false, k);
    }
  }
  std::unique_ptr<RefinementProblem> other = solve_from(true, best->link_scale());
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
  // The closure search looks along this path: the links as the matcher says them keep it nearest
  // the scans (on freiburg-079 with a drifting odometry the widened links' path found too few
  // closures: 0.70 m ATE at the end, 0.16 m from the links as they are).
  MappingOptions o = options;
  if (!options.refine_link_noise_in_search) o.refine_link_noise_max_scale = 1.0;
  return solve_motion_only(steps, initial_poses, slam, o, closures, loop, priors, fused_start)
      ->poses();
}

MapRefinement refine_map(const RefinementSteps& steps, const std::vector<Pose2>& initial_poses,
                         const std::vector<Pose2>& initial_vehicles, const SlamOptions& slam,
                         const MappingOptions& options, const std::vector<LoopClosure>& closures,
                         const LoopClosureOptions& loop, std::optional<bool> fused_start,
                         const std::vector<PosePrior>& priors,
                         const std::vector<double>& vehicle_lengths,
                         std::optional<double> link_noise_scale) {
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
  // The links' measured noise (mapping.refine_link_noise_max_scale) applies only where they are
  // in the graph and may be widened; elsewhere a given scale is 1 as a measured one would be.
  const bool measures_links =
      options.refine_scan_links && options.refine_link_noise_max_scale > 1.0;
  const double given_scale = measures_links && link_noise_scale ? *link_noise_scale : 0.0;
  if (initial_vehicles.empty()) {
    // Nothing but the motion factors: without scan links and closures their solution is the
    // dead-reckoned path. Solved whether or not refine_from_odometry asks for the dead-reckoned
    // start: a map whose vehicles the audit dropped (a rerun, which starts from the path they
    // bent) gets the path of a map that never had them. On freiburg-079 with its own poses as
    // odometry, all its vehicles walls: the bent path kept, 0.156 m ATE; solved, 0.099 m.
    bool fused = false;
    std::unique_ptr<RefinementProblem> p = solve_motion_only(
        steps, initial_poses, slam, options, closures, loop, priors, &fused, given_scale);
    out.started_from_odometry = true;
    if (!options.refine_from_odometry) {
      // The given path as a third start, kept where it ends cheaper.
      auto q = std::make_unique<RefinementProblem>(steps, slam, options, initial_poses,
                                                   std::vector<Pose2>{}, closures, loop, priors);
      q->set_link_scale(p->link_scale());
      q->solve();
      if (q->current_cost() < p->current_cost()) {
        p = std::move(q);
        out.started_from_odometry = false;
      }
    }
    out.fused_start = fused;
    out.motion_fused = fused;
    out.link_noise_scale = p->link_scale();
    out.step_poses = p->poses();
    out.closures = p->closures();
    out.closures_dropped = p->closures_dropped();
    return out;
  }
  // The second start: the dead-reckoned path whose motion-only solution won
  // (solve_motion_only), from which the vehicles are placed.
  // The links' measured noise (mapping.refine_link_noise_max_scale) comes from the same solve,
  // unless given: with both given, no motion-only solve is needed.
  double link_scale = given_scale > 0.0 ? given_scale : 1.0;
  if ((options.refine_from_odometry && !fused_start) || (measures_links && given_scale <= 0.0)) {
    bool fused = false;
    link_scale = solve_motion_only(steps, initial_poses, slam, options, closures, loop, priors,
                                   &fused, given_scale)
                     ->link_scale();
    if (!fused_start) fused_start = fused;
    out.motion_fused = fused;
  } else if (!measures_links) {
    // A given start was decided at the links' own scale, as solve_motion_only would here.
    out.motion_fused = fused_start;
  }
  out.fused_start = fused_start.value_or(false);
  out.link_noise_scale = link_scale;
  auto solve = [&](bool from_odometry, int* iterations, double* cost_before) {
    auto problem =
        std::make_unique<RefinementProblem>(steps, slam, options, initial_poses, initial_vehicles,
                                            closures, loop, priors, vehicle_lengths);
    problem->set_link_scale(link_scale);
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
  std::unique_ptr<RefinementProblem> best = solve(false, &out.iterations, &out.cost_before);
  if (options.refine_from_odometry) {
    int iterations = 0;
    double cost_before = 0.0;
    std::unique_ptr<RefinementProblem> other = solve(true, &iterations, &cost_before);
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
  RefinementProblem& problem = *best;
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
