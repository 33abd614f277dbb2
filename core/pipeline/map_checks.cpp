#include "core/pipeline/map_checks.h"

#include "core/mapping/duplicate_vehicles.h"
#include "core/mapping/map_audit.h"
#include "core/mapping/map_rebuild.h"

namespace parkmap {
namespace {

// The audit's scans: every step's kept points at `step_poses`, with the step's time.
std::vector<AuditScan> audit_scans(const RefinementSteps& steps,
                                   const std::vector<Pose2>& step_poses,
                                   const Trajectory& trajectory) {
  std::vector<AuditScan> scans;
  scans.reserve(steps.size());
  for (size_t i = 0; i < steps.size(); ++i)
    scans.push_back({steps[i]->scan_points, steps[i]->sensor_in_robot.translation(), step_poses[i],
                     trajectory[static_cast<size_t>(steps[i]->scan)].t_s});
  return scans;
}

// The counts of the audit and the rebuild across a refinement run again afterwards.
void keep_counts(const MapRefinement& from, MapRefinement& to) {
  to.audited = from.audited;
  to.audit_dropped = from.audit_dropped;
  to.rebuilt = from.rebuilt;
  to.rebuild_dropped = from.rebuild_dropped;
  to.rebuild_added = from.rebuild_added;
  to.rebuild_unassociated = from.rebuild_unassociated;
}

}  // namespace

// From the dead-reckoned path a vehicle starts at the mean of its sightings along it,
// between the places a drifted path gives it on each lap; the solve kept such vehicles a car
// length off (the campus preset's seed 1, two cars) or a bay off (the big garage, filter seed 6:
// precision 0.66, recall 0.42, the path right at 0.08 m), and its cost, within
// refine_start_margin of the other's, still won.
MappingOptions rerun_options(const Params& params, const MapRefinement& r) {
  MappingOptions o = params.mapping;
  if (r.rebuilt) o.refine_from_odometry = false;
  return o;
}

// The map vehicles' lengths for the refinement's re-centring: the vans' (a measured length of
// at least kVanMinMeasuredLength_m), 0 for the others and with mapping.refine_recentre off. A
// van's 5.3-6.5 m puts a model-length view's centre 0.4-1 m off; a car's measured length errs
// about as much as the model's 4.5 m (re-centring every measured vehicle took surface-lot's
// centre RMSE from 0.14 to 0.18 m, and the lap study's from 0.158 to 0.160 m).
std::vector<double> measured_lengths(const std::vector<MapVehicle>& vehicles,
                                     const MappingOptions& options) {
  std::vector<double> out;
  out.reserve(vehicles.size());
  for (const MapVehicle& v : vehicles)
    out.push_back(options.refine_recentre && v.size_class == SizeClass::kVan ? v.length_m : 0.0);
  return out;
}

// Whether the map-level audit (map_audit.h) runs at the end: any of its tests on.
bool audits(const Params& p) {
  return p.structure.map_max_rays_through >= 0 || p.structure.map_max_points_inside >= 0 ||
         p.structure.map_min_free_flanks > 0;
}

// The map-level audit's verdicts (map_audit.h) at the refined path and poses of `r`: the
// vehicles it drops go from `map`, `r`'s vehicles and `initial` alike.
int drop_audited(const RefinementSteps& steps, const Params& params, std::vector<Pose2>& initial,
                 VehicleMap& map, MapRefinement& r) {
  if (map.vehicles.empty()) return 0;
  const std::vector<AuditScan> scans = audit_scans(steps, r.step_poses, map.trajectory);
  std::vector<AuditedVehicle> boxes;
  for (size_t j = 0; j < map.vehicles.size(); ++j) {
    const MapVehicle& v = map.vehicles[j];
    boxes.push_back({{r.vehicles[j], v.length_m, v.width_m}, v.first_seen_s, v.last_seen_s});
  }
  const std::vector<VehicleAudit> audit = audit_vehicles(boxes, scans, params.structure);
  std::vector<MapVehicle> kept;
  std::vector<Pose2> kept_poses, kept_initial;
  for (size_t j = 0; j < audit.size(); ++j) {
    if (!audit[j].keep) continue;
    kept.push_back(map.vehicles[j]);
    kept_poses.push_back(r.vehicles[j]);
    kept_initial.push_back(initial[j]);
  }
  const int dropped = static_cast<int>(map.vehicles.size() - kept.size());
  if (r.audited == 0) r.audited = static_cast<int>(audit.size());
  r.audit_dropped += dropped;
  map.vehicles = std::move(kept);
  r.vehicles = std::move(kept_poses);
  initial = std::move(kept_initial);
  return dropped;
}

// The map-level audit (map_audit.h) with the refined path `r`: the vehicles it drops were
// structure, whose observations bent the path, so the refinement runs again without them (from
// the same start as `r`: the filter's `poses` and the vehicles' `initial` poses).
void audit_map(const RefinementSteps& steps, const Params& params, const std::vector<Pose2>& poses,
               std::vector<Pose2> initial, const std::vector<LoopClosure>& closures,
               const std::vector<PosePrior>& priors, VehicleMap& map, MapRefinement& r) {
  if (drop_audited(steps, params, initial, map, r) == 0) return;
  const MapRefinement before = r;
  r = refine_map(steps, poses, initial, params.slam, rerun_options(params, before), closures,
                 params.loop, before.fused_start, priors,
                 measured_lengths(map.vehicles, params.mapping), before.link_noise_scale);
  // The same steps, start, closures and scale: the motion factors' choice is unchanged.
  if (!r.motion_fused) r.motion_fused = before.motion_fused;
  keep_counts(before, r);
}

// The map rebuilt along the refined path (map_rebuild.h). The refinement runs again from its
// own path with the rebuilt vehicles: the filter's path was where its map went wrong (a loop
// closed a bay off), so neither the filter's path nor its vehicles' poses start it.
void rebuild_from_path(const RefinementSteps& steps, const Params& params,
                       const std::vector<LoopClosure>& closures,
                       const std::vector<PosePrior>& priors, VehicleMap& map, MapRefinement& r,
                       std::vector<Pose2>& start, std::vector<Pose2>& initial, bool changed) {
  if (r.step_poses.size() != steps.size()) return;
  std::vector<MapVehicle> refined = map.vehicles;
  for (size_t j = 0; j < refined.size(); ++j) refined[j].pose = r.vehicles[j];
  std::vector<double> times;
  times.reserve(steps.size());
  for (const auto& s : steps) times.push_back(map.trajectory[static_cast<size_t>(s->scan)].t_s);
  const MapRebuild rebuilt =
      rebuild_map(steps, r.step_poses, times, refined, measured_lengths(refined, params.mapping),
                  params.mapping, params.vehicle);
  if (changed || rebuilt.dropped > 0 || rebuilt.added > 0) {
    std::vector<Pose2> poses;
    for (const MapVehicle& v : rebuilt.vehicles) poses.push_back(v.pose);
    MapRefinement before = r;
    before.rebuilt = true;
    r = refine_map(steps, before.step_poses, poses, params.slam, rerun_options(params, before),
                   closures, params.loop, std::nullopt, priors,
                   measured_lengths(rebuilt.vehicles, params.mapping), before.link_noise_scale);
    keep_counts(before, r);
    start = before.step_poses;
    initial = std::move(poses);
    // The filter's vehicles keep their own record (ids, sizes, sightings), at the poses refined.
    map.vehicles = rebuilt.vehicles;
  }
  r.rebuild_dropped = rebuilt.dropped;
  r.rebuild_added = rebuilt.added;
  r.rebuild_unassociated = rebuilt.unassociated;
}

// Duplicates of one place (duplicate_vehicles.h), told apart at the refined poses of `r`. The
// refinement runs again from its own solution, so the duplicate's observations go to the
// vehicle that stays.
void merge_duplicates(const RefinementSteps& steps, const Params& params,
                      const std::vector<LoopClosure>& closures,
                      const std::vector<PosePrior>& priors, VehicleMap& map, MapRefinement& r) {
  if (map.vehicles.size() < 2) return;
  std::vector<MapVehicle> refined = map.vehicles;
  for (size_t j = 0; j < refined.size(); ++j) refined[j].pose = r.vehicles[j];
  merge_duplicate_vehicles(refined, params.mapping.refine_duplicate_overlap);
  const int merged = static_cast<int>(map.vehicles.size() - refined.size());
  if (merged > 0) {
    std::vector<Pose2> start;
    for (const MapVehicle& v : refined) start.push_back(v.pose);
    const MapRefinement before = r;
    // The links' noise as measured the first time (from the filter's path, where this one
    // starts from the refined path: the motion factors are the same), and so the motion
    // factors' choice of start: the dead-reckoned paths are composed from the first pose,
    // which the refinement held fixed unless priors let it move.
    const std::optional<bool> fused = priors.empty() ? before.motion_fused : std::nullopt;
    r = refine_map(steps, before.step_poses, start, params.slam, rerun_options(params, before),
                   closures, params.loop, fused, priors, measured_lengths(refined, params.mapping),
                   before.link_noise_scale);
    keep_counts(before, r);
    map.vehicles = std::move(refined);
  }
  r.duplicates_merged = merged;
}

}  // namespace parkmap
