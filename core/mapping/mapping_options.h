#pragma once
// Map construction: merging particle hypotheses (4) and rescuing rejected ones (4.1).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct MappingOptions {
  double similarity_threshold = 0.6;  // rescue when min(f, g) exceeds this (eqs. 2-3)
  double rescue_noise_scale = 2.0;    // rescued hypotheses are this much noisier (std factor)
  int min_observations = 2;           // a map vehicle needs this many observations
  double min_group_weight = 0.3;      // a landmark's group (its particles) must weigh this much
  double conflict_overlap = 0.3;      // groups whose boxes overlap more (f, eq. 2) conflict
  int merge_every_scans = 25;         // the pipeline re-merges the map this often (and at the end)
  // Scans between update steps whose accepted hypothesis matches a landmark of the best particle
  // (min(f, g) > similarity_threshold) count towards min_observations (confirmations.h), this
  // many of them as one observation; 0: only the update steps' observations count (the paper).
  // 16 laps: recall 0.938 -> 0.964 (1, 3, 4, 6: 0.974, 0.969, 0.967, 0.964), precision 1.000 ->
  // 0.997; straight street seeds 1-3 and campus: 3 facade pieces more in 9 runs (1: 9).
  int confirmations_per_observation = 6;
  // Least-squares refinement of the final map and path (map_refinement.h); 0 passes: off (the
  // paper's method).
  int refine_passes = 3;           // data association passes (re-associating in between)
  int refine_iterations = 25;      // Levenberg-Marquardt iterations per pass at most
  double refine_gate_chi2 = 16.0;  // Mahalanobis squared distance of an association, 3 dof
  double refine_huber = 2.0;       // whitened residual beyond which a factor's weight falls
  double refine_keyframe_m = 0.0;  // update steps closer than this along the odometry share a pose
  // Also estimate the odometry's scale errors and heading drift (map_refinement.h). With the
  // scan links they are observable on any path, not only on loops: on the real logs with a
  // drifting odometry (2 %, 0.01 rad/m) it took the ATE from 2.0-5.0 m to 0.24-4.5 m, and the
  // simulated laps from 0.114 to 0.101 m.
  bool refine_odometry_calibration = true;
  // Also start the refinement from the dead-reckoned path (the motion links composed from the
  // first step) and keep whichever solution has the lower cost (issue 19). The filter's mean path
  // is biased where no vehicle holds it (particles spread along arcs; resampling picks one
  // lineage), so from it the solve can end far from an exact odometry's path; without
  // vehicles the dead-reckoned path is the solution.
  bool refine_from_odometry = true;
  // ... and keep the dead-reckoned start's unless the filter start's cost is lower by more than
  // this share of it. On the simulated laps both starts end at the same cost; on freiburg-campus
  // with its own poses as odometry, where structure left in the map lets a wrong path explain
  // the observations about as well, the filter start's solution was 0.4-6 % cheaper and 7-24 m
  // off the (exact) dead-reckoned path; on aces 13 % cheaper and 2.8 m off (0.0 m from the
  // dead-reckoned start).
  double refine_start_margin = 0.5;
  // Scan-matching links in the refinement's pose graph (issue 18): every update step's scan is
  // matched against a submap of the previous steps' scans from the odometry's guess (the
  // filter's motion without odometry), and the relative motion found, with its covariance, is a
  // robust factor between the two steps' poses beside the odometry's. Where odometry and scans
  // agree the path is stiff, so vehicles wrongly placed on structure cannot bend it; without
  // odometry they replace the random walk.
  bool refine_scan_links = true;
  // The dead-reckoned start (refine_from_odometry, and the loop closure search's path) is the
  // odometry's, or the odometry fused step by step with the scan links when the motion factors'
  // solution from the latter is cheaper by more than this share (map_refinement.cpp).
  double refine_fused_start_margin = 0.01;
  // The scan links' noise measured in the run (link_noise_scale.h): after the motion factors'
  // first solve, the links' covariance is widened by the factor k that makes the odometry and
  // the links disagree as their covariances say at the chi2 quantile refine_link_noise_quantile
  // (at most refine_link_noise_max_scale; 1: the matcher's covariance as it is); with
  // refine_link_noise_closures the loop closures' and long links' too (the same matcher).
  // k is 1 on all 16 simulated laps and the straight street (their outputs unchanged) and 2.5-10
  // on the real CARMEN logs, where every indoor drifting run and every exact one but
  // freiburg-079's ends nearer the reference (docs/graph.md, "The scan links' noise measured in the
  // run").
  double refine_link_noise_max_scale = 100.0;
  double refine_link_noise_quantile = 0.9;
  bool refine_link_noise_closures = true;
  // ... and also in the motion factors' path the loop closure search starts from
  // (motion_only_path); false: that path keeps the links as the matcher says them.
  bool refine_link_noise_in_search = false;
  // After the refinement, vehicles whose boxes overlap by more than this (f, eq. 2) are one
  // (duplicate_vehicles.h) and the refinement runs again with one of them (< 0: off).
  double refine_duplicate_overlap = 0.3;
  // Map vehicles carry the size the detector measured and a class (vehicle_size_estimate.h,
  // issue 19); false: every one the model size, class unknown (the paper).
  bool measured_size = true;
  // The refinement re-centres an associated observation that assumed the model length with its
  // vehicle's measured length, for vans (refinement_step.h recentred(), pipeline_map.cpp: the
  // centre of a model-length view sits 0.5 x (model - measured) off along the axis, 0.4-1 m for
  // a van; slam.use_landmark_size does it inside the filter, which made its path worse).
  // herringbone-vans seeds 1-3: centre RMSE 0.277 / 0.261 / 0.183 -> 0.219 / 0.201 / 0.132 m.
  bool refine_recentre = true;
  // After the refinement, the vehicle map rebuilt from the observations along the refined path
  // (map_rebuild.h, issue 18): vehicles no observation lands on any more are dropped, the
  // observations that land on none clustered into new vehicles, and the refinement and the map
  // audit run again (core/pipeline/map_checks.h). Where the filter closed a loop a bay off, its
  // map kept copies of cars one bay along and lacked the cars it saw while off. Big garage, 10
  // filter seeds: 8/10 -> 10/10 runs meet issue 18's bars (seed 5 precision 0.618 -> 0.991,
  // recall 0.458 -> 0.941); docs/graph.md.
  bool rebuild_from_path = true;

  template <class V>
  void visit(V& v) {
    v("similarity_threshold", similarity_threshold,
      FieldSpec{0.0, 1.0, "", "min(f, g) above which a rejected hypothesis is rescued"});
    v("rescue_noise_scale", rescue_noise_scale,
      FieldSpec{1.0, 100.0, "", "observation noise factor of rescued hypotheses (4.1)"});
    v("min_observations", min_observations,
      FieldSpec{1, 1000, "", "observations needed before a vehicle enters the map"});
    v("min_group_weight", min_group_weight,
      FieldSpec{0.0, 1.0, "", "total particle weight a landmark needs to enter the map"});
    v("conflict_overlap", conflict_overlap,
      FieldSpec{0.0, 1.0, "",
                "overlap f (eq. 2) above which two merged landmarks are one vehicle"});
    v("merge_every_scans", merge_every_scans,
      FieldSpec{1, 100000, "scans", "how often the pipeline rebuilds the merged map"});
    v("confirmations_per_observation", confirmations_per_observation,
      FieldSpec{0, 1000, "scans",
                "detections between update steps that count as one observation (0: none)"});
    v("refine_passes", refine_passes,
      FieldSpec{0, 20, "", "least-squares refinement of the final map and path: passes (0: off)"});
    v("refine_iterations", refine_iterations,
      FieldSpec{1, 200, "", "Levenberg-Marquardt iterations per refinement pass at most"});
    v("refine_gate_chi2", refine_gate_chi2,
      FieldSpec{1.0, 1000.0, "", "refinement: Mahalanobis squared distance of an association"});
    v("refine_huber", refine_huber,
      FieldSpec{0.1, 100.0, "", "refinement: whitened residual beyond which weights fall (Huber)"});
    v("refine_keyframe_m", refine_keyframe_m,
      FieldSpec{0.0, 50.0, "m",
                "refinement: one pose per this much travel (0: every update step)"});
    v("refine_odometry_calibration", refine_odometry_calibration,
      FieldSpec{0, 1, "",
                "refinement: estimate the odometry's scale errors and heading drift too"});
    v("refine_from_odometry", refine_from_odometry,
      FieldSpec{0, 1, "",
                "refinement: also start from the dead-reckoned path, keep the lower cost"});
    v("refine_start_margin", refine_start_margin,
      FieldSpec{0.0, 1.0, "",
                "refinement: the filter start must beat the dead-reckoned by this share of cost"});
    v("refine_scan_links", refine_scan_links,
      FieldSpec{0, 1, "",
                "refinement: scan-matching links between update steps in the pose graph"});
    v("refine_fused_start_margin", refine_fused_start_margin,
      FieldSpec{0.0, 1.0, "",
                "refinement: start from odometry fused with scan links if this much cheaper"});
    v("refine_link_noise_max_scale", refine_link_noise_max_scale,
      FieldSpec{1.0, 1000.0, "",
                "refinement: widen the scan links' covariance by their measured noise, at most"});
    v("refine_link_noise_quantile", refine_link_noise_quantile,
      FieldSpec{0.05, 0.95, "",
                "refinement: the links' chi2 quantile their measured noise matches"});
    v("refine_link_noise_closures", refine_link_noise_closures,
      FieldSpec{0, 1, "",
                "refinement: widen the loop closures' covariance by the same measured factor"});
    v("refine_link_noise_in_search", refine_link_noise_in_search,
      FieldSpec{0, 1, "",
                "refinement: the closure search's path widens the links by the same factor too"});
    v("refine_duplicate_overlap", refine_duplicate_overlap,
      FieldSpec{-1.0, 1.0, "",
                "refinement: vehicles overlapping more than this afterwards are one (-1 = off)"});
    v("measured_size", measured_size,
      FieldSpec{0, 1, "", "map vehicles carry their measured length, width and class"});
    v("refine_recentre", refine_recentre,
      FieldSpec{0, 1, "",
                "refinement: re-centre model-length views of a van with its measured length"});
    v("rebuild_from_path", rebuild_from_path,
      FieldSpec{0, 1, "",
                "refinement: rebuild the vehicles from the observations along the refined path"});
  }
};

}  // namespace parkmap
