#pragma once
// Laser odometry by scan-to-submap matching (beyond the paper): the local submap, the correlative
// search window and the refinement. Metres and radians; all of them tunable from the studio.
#include "core/geometry/field_spec.h"

namespace parkmap {

struct ScanMatchOptions {
  // Submap (core/scanmatch/local_submap.h).
  double resolution_m = 0.05;            // fine cell size of the submap's distance field
  double field_max_distance_m = 0.3;     // distances are truncated here: the refinement's reach
  int submap_scans = 20;                 // a submap holds at most this many scans, at least half
  double link_gap_base_m = 0.1;          // consecutive returns are one surface (the field holds
  double link_min_incidence_rad = 0.17;  // the line between) when their gap is below this plus
                                         // the spacing of a surface seen at this grazing angle
  double line_tolerance_m = 0.02;        // a surface's outline is simplified to this tolerance
  // Scan points used for matching (core/scanmatch/scan_points.h).
  double min_range_m = 0.1;       // returns closer than this are ignored (the robot itself)
  double max_range_m = 30.0;      // ... and farther than this (long, sparse, noisy returns)
  double point_spacing_m = 0.15;  // decimation: kept points are at least this far apart
  int max_points = 100;           // ... and at most this many, spread over the scan
  int min_points = 20;            // fewer usable points: rejected (kTooFewPoints)
  // Correlative search (core/scanmatch/correlative_search.h).
  double linear_search_window_m = 0.5;      // +- around the initial guess, in x and in y
  double angular_search_window_rad = 0.26;  // +- around the initial guess (15 deg)
  double angular_search_step_rad = 0.0175;  // heading step of the search (1 deg; the
                                            // refinement resolves below it)
  int coarse_factor = 4;                    // coarse search cell = this many fine cells
  // Poses scoring at most this are not searched (0: all): where a match below it is refused
  // anyway (loop closure), the branch-and-bound prunes them from the start.
  double search_floor_score = 0.0;
  double kernel_sigma_m = 0.1;  // score of a point at distance d: exp(-d^2 / 2 s^2)
  // Refinement (core/scanmatch/scan_refinement.h).
  int refine_iterations = 12;  // Gauss-Newton iterations at most
  double huber_m = 0.05;       // residuals beyond this are down-weighted
  double min_sigma_m = 0.02;   // floor of the per-point residual std (covariance)
  // Acceptance.
  double min_score = 0.45;             // mean point score in [0, 1] below this: kLowScore
  double min_constraint = 0.03;        // weakest direction's information per point below
                                       // this (1 = every point's normal along it): kDegenerate
  int max_consecutive_rejections = 5;  // LaserOdometry restarts its submap after this many
  // As FastSLAM's motion (core/pipeline/laser_motion.h): the match covariance times this, plus
  // these stds squared per match (neighbouring points' errors are not independent).
  double covariance_scale = 2.0;
  double motion_sigma_floor_m = 0.005;
  double motion_sigma_floor_rad = 0.002;
  // Laser only, the matched poses are filtered by a constant-velocity model
  // (core/scanmatch/velocity_filter.h) with these acceleration stds; a match farther from the
  // prediction than velocity_gate_chi2 (Mahalanobis^2, 0: never) is not used.
  double velocity_accel_mps2 = 2.0;
  double velocity_yaw_accel_radps2 = 1.0;
  double velocity_gate_chi2 = 0.0;
  // Laser only, a matched scan goes into the submap once the path has moved this far (or
  // turned this much) since the last scan that went in; 0: every scan. 0.1 m / 0.05 rad halved
  // the laser odometry's error on the garage and angled laps but not the final paths' mean
  // over three filter seeds (docs/slam.md, "Laser only on the simulated laps"): off.
  double laser_only_insert_m = 0.0;
  double laser_only_insert_rad = 0.0;

  template <class V>
  void visit(V& v) {
    v("resolution_m", resolution_m, FieldSpec{0.01, 0.5, "m", "submap distance-field cell size"});
    v("field_max_distance_m", field_max_distance_m,
      FieldSpec{0.05, 2.0, "m", "submap distance field truncation (refinement reach)"});
    v("submap_scans", submap_scans, FieldSpec{2, 1000, "", "scans per submap at most"});
    v("link_gap_base_m", link_gap_base_m,
      FieldSpec{0.0, 2.0, "m", "consecutive returns closer than this are joined by a line"});
    v("link_min_incidence_rad", link_min_incidence_rad,
      FieldSpec{0.02, 1.5, "rad", "returns are joined up to the spacing of this grazing angle"});
    v("line_tolerance_m", line_tolerance_m,
      FieldSpec{0.0, 0.5, "m", "tolerance of the simplified surface outlines in the submap"});
    v("min_range_m", min_range_m, FieldSpec{0.0, 10.0, "m", "returns closer are ignored"});
    v("max_range_m", max_range_m, FieldSpec{1.0, 200.0, "m", "returns farther are ignored"});
    v("point_spacing_m", point_spacing_m,
      FieldSpec{0.0, 2.0, "m", "minimum spacing of the matched scan points"});
    v("max_points", max_points, FieldSpec{10, 2000, "", "matched scan points at most"});
    v("min_points", min_points, FieldSpec{3, 1000, "", "fewer usable points reject the match"});
    v("linear_search_window_m", linear_search_window_m,
      FieldSpec{0.0, 5.0, "m", "search window +- in x and y around the initial guess"});
    v("angular_search_window_rad", angular_search_window_rad,
      FieldSpec{0.0, 3.1416, "rad", "search window +- in heading around the initial guess"});
    v("angular_search_step_rad", angular_search_step_rad,
      FieldSpec{0.001, 0.2, "rad", "heading step of the correlative search"});
    v("coarse_factor", coarse_factor, FieldSpec{2, 16, "", "coarse search cell in fine cells"});
    v("kernel_sigma_m", kernel_sigma_m,
      FieldSpec{0.01, 1.0, "m", "std of the point score kernel (search and score)"});
    v("refine_iterations", refine_iterations,
      FieldSpec{0, 100, "", "Gauss-Newton refinement iterations at most"});
    v("huber_m", huber_m, FieldSpec{0.001, 1.0, "m", "refinement robust loss threshold"});
    v("min_sigma_m", min_sigma_m,
      FieldSpec{0.001, 1.0, "m", "floor of the residual std used for the covariance"});
    v("search_floor_score", search_floor_score,
      FieldSpec{0.0, 1.0, "", "correlative search: poses scoring at most this are skipped"});
    v("min_score", min_score, FieldSpec{0.0, 1.0, "", "matches scoring less are rejected"});
    v("min_constraint", min_constraint,
      FieldSpec{0.0, 1.0, "", "weakest direction's information per point (degeneracy)"});
    v("max_consecutive_rejections", max_consecutive_rejections,
      FieldSpec{1, 1000, "", "laser odometry restarts its submap after this many rejections"});
    v("covariance_scale", covariance_scale,
      FieldSpec{0.01, 1000.0, "", "match covariance scale when used as the motion"});
    v("motion_sigma_floor_m", motion_sigma_floor_m,
      FieldSpec{0.0, 1.0, "m", "translation std added per match used as the motion"});
    v("motion_sigma_floor_rad", motion_sigma_floor_rad,
      FieldSpec{0.0, 1.0, "rad", "heading std added per match used as the motion"});
    v("velocity_accel_mps2", velocity_accel_mps2,
      FieldSpec{0.01, 100.0, "m/s^2", "laser only: acceleration std of the velocity filter"});
    v("velocity_yaw_accel_radps2", velocity_yaw_accel_radps2,
      FieldSpec{0.01, 100.0, "rad/s^2", "laser only: yaw acceleration std of the velocity filter"});
    v("velocity_gate_chi2", velocity_gate_chi2,
      FieldSpec{0.0, 1000.0, "", "laser only: matches beyond this from the prediction unused"});
    v("laser_only_insert_m", laser_only_insert_m,
      FieldSpec{0.0, 10.0, "m", "laser only: travel between scans put into the submap"});
    v("laser_only_insert_rad", laser_only_insert_rad,
      FieldSpec{0.0, 3.1416, "rad", "laser only: turn between scans put into the submap"});
  }
};

}  // namespace parkmap
