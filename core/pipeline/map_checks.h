#pragma once
// The end-of-run checks of the final map (Pipeline::build_map, pipeline_map.cpp): the map-level
// audit (core/mapping/map_audit.h) and the merge of duplicates (duplicate_vehicles.h), each of
// which runs the refinement again without what it drops, and the vans' lengths the refinement
// re-centres with.
#include <vector>

#include "core/graph/loop_closure.h"
#include "core/mapping/map_refinement.h"
#include "core/mapping/pose_prior.h"
#include "core/mapping/vehicle_map.h"
#include "core/pipeline/params.h"

namespace parkmap {

// The map vehicles' lengths for the refinement's re-centring (mapping.refine_recentre): a van's
// measured length, 0 for the others.
std::vector<double> measured_lengths(const std::vector<MapVehicle>& vehicles,
                                     const MappingOptions& options);

// Whether the map-level audit runs at the end (either of its limits on).
bool audits(const Params& p);

// The map-level audit's verdicts at the refined path and vehicle poses of `r`, without
// refining again: the vehicles it drops go from `map`, r.vehicles and `initial` (one start pose
// per map vehicle) alike, so that the three stay index for index. Adds to r.audit_dropped (and
// sets r.audited the first time); returns how many it dropped.
int drop_audited(const RefinementSteps& steps, const Params& params, std::vector<Pose2>& initial,
                 VehicleMap& map, MapRefinement& r);

// The map-level audit with the refined path `r` (drop_audited): the vehicles it drops from
// `map` were structure, whose observations bent the path, so `r` is refined again without them
// (from the same start: the filter's `poses` and the vehicles' `initial` poses).
void audit_map(const RefinementSteps& steps, const Params& params, const std::vector<Pose2>& poses,
               std::vector<Pose2> initial, const std::vector<LoopClosure>& closures,
               const std::vector<PosePrior>& priors, VehicleMap& map, MapRefinement& r);

// The mapping options of a refinement run again on `r`'s result (the rebuild, the audit, the
// duplicate merge): params.mapping, but after the rebuild (r.rebuilt) the path is the refined one
// and every vehicle was landed from it, so the dead-reckoned start (refine_from_odometry) is not
// tried again.
MappingOptions rerun_options(const Params& params, const MapRefinement& r);

// The map rebuilt from the observations along the refined path of `r` (map_rebuild.h): `map`'s
// vehicles no observation lands on are dropped, the new ones added, and `r` refined again from
// its own path with them. `start` and `initial` (the audit's start: the filter's path and the
// vehicles' initial poses) become that refinement's start, `r`'s path and the rebuilt vehicles'
// poses, where the vehicles changed (or `changed`: `map` lost vehicles since `r` was solved);
// that refinement starts from `r`'s path alone (not from the dead-reckoned one) and sets
// r.rebuilt. Fills r.rebuild_*.
void rebuild_from_path(const RefinementSteps& steps, const Params& params,
                       const std::vector<LoopClosure>& closures,
                       const std::vector<PosePrior>& priors, VehicleMap& map, MapRefinement& r,
                       std::vector<Pose2>& start, std::vector<Pose2>& initial,
                       bool changed = false);

// Duplicates of one place, told apart at the refined poses of `r`, merged in `map`; `r` is
// refined again from its own solution, so the duplicate's observations go to the vehicle that
// stays. Fills r.duplicates_merged.
void merge_duplicates(const RefinementSteps& steps, const Params& params,
                      const std::vector<LoopClosure>& closures,
                      const std::vector<PosePrior>& priors, VehicleMap& map, MapRefinement& r);

}  // namespace parkmap
