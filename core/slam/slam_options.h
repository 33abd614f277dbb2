#pragma once
// FastSLAM with vehicle landmarks (paper sections 2 and 4).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct SlamOptions {
  int particles = 100;
  // With odometry, the filter updates once the robot has moved this far or turned this much
  // since the last update (consecutive scans at 75 Hz repeat nearly the same, correlated
  // detections; counting each would make the filter overconfident: measured on the simulator
  // presets, 0.5 m / 0.1 rad gave a third less trajectory error than 0.2 m / 0.05 rad).
  // Without odometry: every scan.
  double update_distance_m = 0.5;
  double update_angle_rad = 0.1;
  bool improved_proposal = true;  // FastSLAM 2.0 proposal (false: FastSLAM 1.0)
  // What drives the proposal (core/pipeline/motion_source.h): 0 odometry (the paper; a random
  // walk without odometry), 1 scan matching (laser only), 2 fused (odometry and scan matching by
  // their covariances), -1 automatic: the odometry on scans that have it, scan matching on the
  // others (so a log with odometry runs the paper's method unchanged; fused is one setting away).
  int motion = -1;
  // Odometry noise as stds accumulated over one metre / one radian (variance grows linearly
  // with the motion, motion_model.h).
  double odom_noise_trans_per_m = 0.02;  // std of translation error over a metre travelled
  double odom_noise_rot_per_rad = 0.03;  // std of rotation error over a radian turned
  double odom_noise_rot_per_m = 0.005;   // std of rotation error (rad) over a metre travelled
  double random_walk_trans_m = 0.05;     // laser-only mode: std per scan of translation
  double random_walk_rot_rad = 0.02;     // laser-only mode: std per scan of rotation
  double obs_sigma_xy_m = 0.11;          // observation noise of a vehicle centre
  // ... plus this along its axis: with a short side seen and the model length assumed (true
  // lengths vary), with the length measured, with no short side seen (vehicle_slam_observation.h).
  // Defaults: 0.18 for all three (the previous model). Over full laps of the 4 presets x 4
  // seeds (scripts/study-slam, docs/slam.md) 0.18 / 0.06 / 0.6 m with obs_sigma_xy_per_m 0.01
  // gave trajectory RMSE 0.304 m against 0.334 m, within the study's seed-to-seed spread, but
  // made every 600-scan cut of the pipeline test worse (garage_1 centre 0.253 m > 0.25,
  // angled_1 precision 0.85 < 0.9 with 0.06 / 0.6 alone): not the default yet.
  double obs_sigma_along_m = 0.18;
  double obs_sigma_along_measured_m = 0.18;
  double obs_sigma_along_unseen_m = 0.18;
  // Landmarks keep the lengths/widths measured in their views and re-centre model-size views
  // with them (vehicle_size.h). Off: over the same study it made the trajectory worse (0.378
  // against 0.325 m), see docs/slam.md.
  bool use_landmark_size = false;
  double obs_sigma_xy_per_m = 0.005;  // ... growing with the range to the vehicle
  // Correlated observation errors (landmark_decorrelation.h); 0: off. Floors under a vehicle
  // landmark's std along / across its axis and of its angle, and the view change (rad, bearing
  // and log range) a landmark needs between two updates the filter uses. Off: over the 16-run
  // full-lap study (docs/slam.md, session 4) every setting tried made the trajectory worse
  // (theta floor 0.015 rad: 0.687 m, floors 0.1 / 0.07 m / 0.015 rad: 0.538 m, view change
  // 0.1 / 0.2 rad: 0.534 / 0.467 m, against 0.334 m), with exact odometry too.
  double landmark_floor_along_m = 0.0;
  double landmark_floor_across_m = 0.0;
  double landmark_floor_theta_rad = 0.0;
  double min_view_change_rad = 0.0;
  double obs_sigma_theta_rad = 0.012;           // observation noise of a vehicle axis (side seen)
  double obs_sigma_theta_end_only_rad = 0.035;  // ... when no long side is seen
  double association_gate = 11.34;              // Mahalanobis^2 gate (chi2, 3 dof, 99 %)
  double new_landmark_gate = 30.0;              // a new landmark needs every candidate beyond this
  double association_radius_m = 2.5;        // candidates are searched this far from the observation
  double resample_neff_fraction = 0.5;      // resample when Neff < this * N
  double hit_log_odds = 1.0;                // evidence gained when observed
  double missed_detection_log_odds = -0.4;  // evidence lost when expected but unseen
  double max_log_odds = 4.0;                // evidence saturates here (static world, but bounded)
  double remove_log_odds = -2.0;            // landmarks below this are removed
  double evidence_step_m = 0.5;             // evidence is counted once per this much travel...
  double evidence_step_rad = 0.15;          // ... or this much turn (not per scan: scan-rate free)
  double evidence_range_m = 15.0;           // a vehicle nearer than this should be detected
  double occlusion_margin_m = 0.5;          // a beam this much shorter than the near side hides it
  double index_cell_m = 8.0;                // cell size of the landmark store's spatial key
  int seed = 1;

  template <class V>
  void visit(V& v) {
    v("particles", particles, FieldSpec{1, 5000, "", "number of FastSLAM particles"});
    v("update_distance_m", update_distance_m,
      FieldSpec{0.0, 10.0, "m", "travel between two filter updates (0: every scan)"});
    v("update_angle_rad", update_angle_rad,
      FieldSpec{0.0, 3.2, "rad", "turn between two filter updates"});
    v("improved_proposal", improved_proposal,
      FieldSpec{0, 1, "",
                "sample poses from the motion prior sharpened by the observations (FastSLAM 2.0)"});
    v("motion", motion,
      FieldSpec{-1, 2, "",
                "motion model: 0 odometry (paper), 1 scan matching, 2 fused, -1 odometry "
                "where the source has it, else scan matching"});
    v("odom_noise_trans_per_m", odom_noise_trans_per_m,
      FieldSpec{0.0, 1.0, "m/sqrt(m)", "odometry translation noise: std accumulated over 1 m"});
    v("odom_noise_rot_per_rad", odom_noise_rot_per_rad,
      FieldSpec{0.0, 1.0, "rad/sqrt(rad)",
                "odometry rotation noise: std accumulated over 1 rad turned"});
    v("odom_noise_rot_per_m", odom_noise_rot_per_m,
      FieldSpec{0.0, 1.0, "rad/sqrt(m)",
                "odometry rotation noise: std accumulated over 1 m travelled"});
    v("random_walk_trans_m", random_walk_trans_m,
      FieldSpec{0.0, 5.0, "m", "laser-only motion: translation std per scan"});
    v("random_walk_rot_rad", random_walk_rot_rad,
      FieldSpec{0.0, 1.0, "rad", "laser-only motion: rotation std per scan"});
    v("obs_sigma_xy_m", obs_sigma_xy_m,
      FieldSpec{0.01, 5.0, "m", "vehicle observation noise, centre"});
    v("obs_sigma_along_m", obs_sigma_along_m,
      FieldSpec{0.0, 5.0, "m",
                "vehicle observation noise, centre, added along the axis (model length assumed)"});
    v("obs_sigma_along_measured_m", obs_sigma_along_measured_m,
      FieldSpec{0.0, 5.0, "m", "... added along the axis when the length was measured"});
    v("obs_sigma_along_unseen_m", obs_sigma_along_unseen_m,
      FieldSpec{0.0, 5.0, "m", "... added along the axis when no short side was seen"});
    v("use_landmark_size", use_landmark_size,
      FieldSpec{0, 1, "",
                "vehicle landmarks keep their measured size and re-centre model-size views"});
    v("obs_sigma_xy_per_m", obs_sigma_xy_per_m,
      FieldSpec{0.0, 0.5, "m/m", "vehicle observation noise, centre, added per metre of range"});
    v("landmark_floor_along_m", landmark_floor_along_m,
      FieldSpec{0.0, 5.0, "m", "vehicle landmark std along its axis is kept above this (0: off)"});
    v("landmark_floor_across_m", landmark_floor_across_m,
      FieldSpec{0.0, 5.0, "m", "... across its axis (0: off)"});
    v("landmark_floor_theta_rad", landmark_floor_theta_rad,
      FieldSpec{0.0, 1.0, "rad", "... of its axis angle (0: off)"});
    v("min_view_change_rad", min_view_change_rad,
      FieldSpec{0.0, 3.2, "rad",
                "a landmark is updated only once its view (bearing, log range) changed this much "
                "(0: every time)"});
    v("obs_sigma_theta_rad", obs_sigma_theta_rad,
      FieldSpec{0.001, 1.0, "rad", "vehicle observation noise, axis, with a long side seen"});
    v("obs_sigma_theta_end_only_rad", obs_sigma_theta_end_only_rad,
      FieldSpec{0.001, 1.0, "rad", "vehicle observation noise, axis, with no long side seen"});
    v("association_gate", association_gate,
      FieldSpec{0.1, 100.0, "", "Mahalanobis squared distance gate for association"});
    v("new_landmark_gate", new_landmark_gate,
      FieldSpec{
          0.1, 1000.0, "",
          "Mahalanobis squared distance beyond which an unmatched observation starts a landmark"});
    v("association_radius_m", association_radius_m,
      FieldSpec{0.1, 50.0, "m", "search radius for association candidates"});
    v("resample_neff_fraction", resample_neff_fraction,
      FieldSpec{0.0, 1.0, "", "resample when Neff falls below this fraction of N"});
    v("hit_log_odds", hit_log_odds,
      FieldSpec{0.0, 10.0, "",
                "log-odds gained by a landmark observed since the last evidence step"});
    v("missed_detection_log_odds", missed_detection_log_odds,
      FieldSpec{-10.0, 0.0, "", "log-odds lost when a landmark in view is not observed"});
    v("max_log_odds", max_log_odds,
      FieldSpec{0.0, 100.0, "", "landmark log-odds saturate at this value"});
    v("remove_log_odds", remove_log_odds,
      FieldSpec{-50.0, 0.0, "", "remove landmarks whose log-odds fall below"});
    v("evidence_step_m", evidence_step_m,
      FieldSpec{0.0, 20.0, "m", "travel between two evidence counts"});
    v("evidence_step_rad", evidence_step_rad,
      FieldSpec{0.0, 3.2, "rad", "turn between two evidence counts"});
    v("evidence_range_m", evidence_range_m,
      FieldSpec{0.0, 100.0, "m", "landmarks nearer than this are expected to be detected"});
    v("occlusion_margin_m", occlusion_margin_m,
      FieldSpec{0.0, 10.0, "m", "beams shorter than a landmark's near side by this hide it"});
    v("index_cell_m", index_cell_m,
      FieldSpec{1.0, 1000.0, "m", "cell size of the landmark store's spatial index"});
    v("seed", seed, FieldSpec{0, 2147483647, "", "random seed"});
  }
};

}  // namespace parkmap
