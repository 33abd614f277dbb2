#pragma once
// Least-squares refinement of the trajectory and the vehicle map once FastSLAM has built them
// (an addition to the paper; issue 4, docs/slam.md "Session 5").
//
// Why: FastSLAM's estimate of the path is, after resampling, one particle lineage for most of a
// lap, i.e. one draw from the posterior, and the map's vehicles were placed from that lineage's
// poses while it explored. Closing a loop corrects the particles' current poses but not where
// their early landmarks sit. Given the map (section 4) and the data association it implies,
// the maximum a posteriori path and map are a small sparse least-squares problem: every FastSLAM
// update step is a pose, every map vehicle a landmark, the odometry between consecutive steps
// and every observation of a map vehicle are factors with the same noise models the filter
// uses (motion_model.h, vehicle_slam_observation.h), and, with mapping.refine_scan_links, the
// scan matcher's measurement of each step's motion (core/pipeline/scan_links.h). It is one pose
// graph (core/graph/pose_graph.h) solved by Ceres (Levenberg-Marquardt, sparse Cholesky), with
// Huber losses against wrong associations and wrong matches, re-associating the observations to
// the refined map between passes. (Issue 18: Ceres replaced a hand-written Gauss-Newton whose
// normal equations eliminated the path onto the vehicles; at equal iterations it ends at a lower
// cost in the same time on the laps, 1.5x the time on the 1,979-step freiburg-campus.)
//
// Frames: step poses and vehicles in the world frame (the first step's pose is held fixed: it
// anchors the frame, as in FastSLAM); observations in each step's sensor frame.
#include <optional>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/graph/loop_closure.h"
#include "core/mapping/mapping_options.h"
#include "core/mapping/pose_prior.h"
#include "core/mapping/refinement_step.h"
#include "core/revisit/saved_map_start.h"
#include "core/slam/slam_options.h"

namespace parkmap {

struct MapRefinement {
  std::vector<Pose2> step_poses;  // refined robot pose per step
  std::vector<Pose2> vehicles;    // refined vehicle poses, theta in (-pi/2, pi/2]
  int observations = 0;           // observations of the steps
  int scan_links = 0;             // scan-matching links between steps in the graph
  int associated = 0;             // ... used in the last pass (associated to a map vehicle)
  double cost_before = 0.0;       // robust cost at the start and at the end (chi2 units)
  double cost_after = 0.0;
  // The odometry's calibration estimated with them (zero when off): measured distance = true x
  // (1 + scale error), measured turn = true x (1 + rotation scale error) + drift x distance.
  double odometry_scale_error = 0.0;
  double odometry_rotation_scale_error = 0.0;
  double odometry_heading_drift_rad_per_m = 0.0;
  int steps = 0;            // poses refined
  double elapsed_ms = 0.0;  // set by the caller that timed it (Pipeline::build_map)
  int iterations = 0;       // successful Levenberg-Marquardt steps, all passes and starts
  // mapping.refine_from_odometry: the solution kept started from the dead-reckoned path; the
  // two solutions' costs with unassociated observations counted at the gate (0 when not run).
  bool started_from_odometry = false;
  double cost_from_filter = 0.0;
  double cost_from_odometry = 0.0;
  // Loop closures (issue 18): the search's counts, not its closures (set by the caller that
  // searched), and the closures the kept solution used; closures_dropped were inconsistent.
  LoopClosureSearch loops;
  std::vector<LoopClosure> closures;
  int closures_dropped = 0;
  // The dead-reckoned start was the odometry fused with the scan links (refine_map's
  // fused_start).
  bool fused_start = false;
  // The factor on the scan links' covariance measured in the run (link_noise_scale.h; 1: off or
  // the links as good as they say).
  double link_noise_scale = 1.0;
  // Which dead-reckoned path the motion factors alone win from at link_noise_scale, for these
  // steps, first pose and closures (what refine_map would decide for a nullopt fused_start; it
  // differs from fused_start where the search decided that at the links' own scale). nullopt:
  // not decided by this refinement (it was given both the start and the scale).
  std::optional<bool> motion_fused;
  // The map-level audit (map_audit.h; set by the caller that ran it): vehicles audited and
  // dropped as structure before the refinement ran again.
  int audited = 0;
  int audit_dropped = 0;
  int duplicates_merged = 0;  // vehicles merged into another afterwards (duplicate_vehicles.h)
  // The map rebuilt along the refined path (map_rebuild.h; set by the caller that ran it): the
  // filter's vehicles dropped, the new ones added, the observations that landed on none.
  // The refinements after the rebuild start from the refined path alone (map_checks.h).
  bool rebuilt = false;
  int rebuild_dropped = 0;
  int rebuild_added = 0;
  int rebuild_unassociated = 0;
  // A run localised in a saved map (issue 20; set by the caller): where the run was placed in
  // it (transform; nullopt when an unknown start was refused: relocalisation.refused says why)
  // and how its steps were tracked there.
  std::optional<SavedMapStart> saved_map;
};

// Refines `initial_poses` (one per step, e.g. the path estimate that goes with the map) and
// `initial_vehicles` (the merged map) together (with mapping.refine_from_odometry also from the
// dead-reckoned path, keeping the lower cost, ties within refine_start_margin to the latter; with
// no vehicles that path is the result); steps without an odometry link are tied to the previous
// one by the laser-only random walk over the scans between them. Cost O(passes x
// iterations x (observations x vehicles + vehicles x (steps + observations) + vehicles^3)).
// Pure function.
// `closures` (loop_closure.h; between steps, by index) are robust factors too; one whose
// residual exceeds loop.max_chi2 after a solve is dropped and the graph solved again.
// `fused_start`: which dead-reckoned path the motion factors start from (the odometry's, or the
// odometry fused with the scan links; map_refinement.cpp), when already decided for the same
// steps, initial poses and closures (motion_only_path's, or an earlier MapRefinement's): the
// vehicles do not enter that decision, so a second refinement without some of them need not
// solve the motion factors twice again. nullopt: decided here.
// `priors` (pose_prior.h; a saved map's, issue 20): absolute robust factors on step poses; with
// any, the first step is not held fixed.
// `vehicle_lengths` (empty, or one per initial vehicle; <= 0: unknown): the vehicles' measured
// lengths; an observation associated to one is re-centred with it (recentred(),
// refinement_step.h) where the view assumed the model length.
// `link_noise_scale`: the factor on the scan links' covariance (MapRefinement::link_noise_scale)
// when already measured for the same steps, initial poses and closures (an earlier
// MapRefinement's: the motion factors alone decide it, so a refinement again without some
// vehicles, after the map audit or the duplicate merge, takes it as it is rather than
// solving the motion factors again to measure it). nullopt: measured here. Only used where the
// scale is measured at all (mapping.refine_scan_links, refine_link_noise_max_scale > 1).
MapRefinement refine_map(const RefinementSteps& steps, const std::vector<Pose2>& initial_poses,
                         const std::vector<Pose2>& initial_vehicles, const SlamOptions& slam,
                         const MappingOptions& options,
                         const std::vector<LoopClosure>& closures = {},
                         const LoopClosureOptions& loop = {},
                         std::optional<bool> fused_start = std::nullopt,
                         const std::vector<PosePrior>& priors = {},
                         const std::vector<double>& vehicle_lengths = {},
                         std::optional<double> link_noise_scale = std::nullopt);

// The path of the motion factors alone (odometry, scan links, `closures`), solved from the
// dead-reckoned path: what loop detection searches from. One pose per step. `fused_start`
// (optional) receives which dead-reckoned path it was solved from. The links' covariance is the
// matcher's unless mapping.refine_link_noise_in_search (then widened as in refine_map).
std::vector<Pose2> motion_only_path(const RefinementSteps& steps,
                                    const std::vector<Pose2>& initial_poses,
                                    const SlamOptions& slam, const MappingOptions& options,
                                    const std::vector<LoopClosure>& closures = {},
                                    const LoopClosureOptions& loop = {},
                                    bool* fused_start = nullptr,
                                    const std::vector<PosePrior>& priors = {});

}  // namespace parkmap
