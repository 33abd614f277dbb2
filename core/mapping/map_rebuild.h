#pragma once
// The vehicle map rebuilt from the observations along the refined path (issue 18, beyond the
// paper). Where the filter closed a loop a bay off before the end, its map holds copies of cars
// one bay along and lacks cars it saw while it was off; the refinement (map_refinement.h) puts
// the path right but keeps the filter's vehicles and associations, so neither the copies go nor
// the missing cars come. Along the right path every observation lands where its car is: a map
// vehicle that no observation lands on any more is dropped, and observations that land on no
// map vehicle are clustered by place (min(f, g) of eqs. 2-3 above
// mapping.similarity_threshold, as the rescue of 4.1) into new vehicles, a cluster seen from at
// least mapping.min_observations steps. Structure among the new ones is the map audit's to drop
// (map_audit.h; the caller runs it afterwards, core/pipeline/map_checks.h).
#include <vector>

#include "core/detection/vehicle_model_options.h"
#include "core/geometry/pose2.h"
#include "core/mapping/mapping_options.h"
#include "core/mapping/refinement_step.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

struct MapRebuild {
  // The vehicles kept (in their input order, as they were) and then the new ones.
  std::vector<MapVehicle> vehicles;
  // For each of `vehicles`, the index of the input vehicle it is (-1: a new one).
  std::vector<int> from;
  int dropped = 0;       // input vehicles no observation lands on
  int added = 0;         // new vehicles from the clusters
  int unassociated = 0;  // observations that landed on no input vehicle
};

// Rebuilds `vehicles` (world frame, at the refined poses) from the observations of `steps` seen
// from `step_poses` (the refined path, one robot pose per step, world frame) at `step_times_s`
// (one per step). An observation lands on the input vehicle nearest in the Mahalanobis sense of
// its noise (sensor frame), within options.refine_gate_chi2, as the refinement associates it
// (re-centred with `vehicle_lengths`, one per vehicle or empty: recentred(), refinement_step.h).
// A new vehicle: the mean of its cluster's observations (axes averaged as doubled angles), the
// measured lengths' mean where some view measured it (with options.measured_size) else the
// model's size (`model`), its observations and sighting times; none that overlaps a kept or an
// earlier new vehicle by more than options.conflict_overlap (f, eq. 2); ids after the largest
// input id. Cost O(observations x (vehicles + clusters)). Pure.
MapRebuild rebuild_map(const RefinementSteps& steps, const std::vector<Pose2>& step_poses,
                       const std::vector<double>& step_times_s,
                       const std::vector<MapVehicle>& vehicles,
                       const std::vector<double>& vehicle_lengths, const MappingOptions& options,
                       const VehicleModelOptions& model);

}  // namespace parkmap
