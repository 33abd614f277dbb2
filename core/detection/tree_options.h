#pragma once
// Tree-trunk extraction (issue 10; Guivant & Nebot's Victoria Park landmarks): small convex
// clusters in front of their background, fitted as circles.
#include "core/geometry/field_spec.h"

namespace parkmap {

struct TreeOptions {
  double min_range_m = 1.0;         // nearer returns are the vehicle itself or clutter
  double max_range_m = 30.0;        // farther trunks subtend too few beams to fit
  double cluster_gap_m = 0.25;      // consecutive beams jumping more than this start a cluster
  double cluster_gap_per_m = 0.01;  // ... plus this per metre of range (beam spacing grows)
  double min_depth_step_m = 1.0;    // both neighbours must be this much farther (object in front)
  int min_beams = 2;                // fewer returns cannot be told from noise
  int max_beams = 40;               // more: a wall, a bush or a car, not a trunk
  double min_diameter_m = 0.1;      // fitted diameter bounds
  double max_diameter_m = 1.2;
  double max_fit_rms_m = 0.05;      // circle fit residual bound (flat or concave: not a trunk)
  double sigma_range_m = 0.3;       // observation noise of the centre along the beam
  double sigma_range_per_m = 0.01;  // ... growing with the range
  double sigma_bearing_rad = 0.02;  // observation noise of the centre across the beam
  double footprint_m = 1.0;         // size of a tree for occlusion/visibility and map conflicts
  // FastSLAM settings used in place of slam.association_radius_m, slam.new_landmark_gate and
  // slam.missed_detection_log_odds when the landmarks are trees: a trunk seen again after a
  // long drift must still find its candidates (a wide search); trunks are often hidden by
  // others or by undergrowth, so a miss weighs less. Tuned on Victoria Park (docs/).
  double association_radius_m = 6.0;
  double new_landmark_gate = 30.0;
  double missed_detection_log_odds = -0.1;

  template <class V>
  void visit(V& v) {
    v("min_range_m", min_range_m,
      FieldSpec{0.0, 100.0, "m", "trunks nearer than this are ignored"});
    v("max_range_m", max_range_m,
      FieldSpec{0.5, 200.0, "m", "trunks farther than this are ignored"});
    v("cluster_gap_m", cluster_gap_m,
      FieldSpec{0.01, 10.0, "m", "range jump between consecutive beams that starts a new cluster"});
    v("cluster_gap_per_m", cluster_gap_per_m,
      FieldSpec{0.0, 1.0, "m/m", "cluster gap added per metre of range"});
    v("min_depth_step_m", min_depth_step_m,
      FieldSpec{0.0, 50.0, "m",
                "both neighbouring beams must be this much farther (or have no return)"});
    v("min_beams", min_beams, FieldSpec{1, 361, "beams", "fewest returns on a trunk"});
    v("max_beams", max_beams, FieldSpec{1, 1000, "beams", "most returns on a trunk"});
    v("min_diameter_m", min_diameter_m, FieldSpec{0.0, 10.0, "m", "smallest trunk diameter"});
    v("max_diameter_m", max_diameter_m, FieldSpec{0.01, 10.0, "m", "largest trunk diameter"});
    v("max_fit_rms_m", max_fit_rms_m,
      FieldSpec{0.001, 1.0, "m", "largest RMS distance of the returns from the fitted circle"});
    v("sigma_range_m", sigma_range_m,
      FieldSpec{0.001, 10.0, "m", "trunk observation noise along the beam"});
    v("sigma_range_per_m", sigma_range_per_m,
      FieldSpec{0.0, 1.0, "m/m", "trunk observation noise along the beam, added per metre"});
    v("sigma_bearing_rad", sigma_bearing_rad,
      FieldSpec{0.0001, 1.0, "rad", "trunk observation noise across the beam (bearing)"});
    v("footprint_m", footprint_m,
      FieldSpec{0.05, 20.0, "m",
                "square a tree occupies for occlusion, visibility and map conflicts"});
    v("association_radius_m", association_radius_m,
      FieldSpec{0.1, 50.0, "m", "trees: search radius for association candidates"});
    v("new_landmark_gate", new_landmark_gate,
      FieldSpec{0.1, 1000.0, "",
                "trees: Mahalanobis squared distance beyond which a trunk starts a landmark"});
    v("missed_detection_log_odds", missed_detection_log_odds,
      FieldSpec{-10.0, 0.0, "", "trees: log-odds lost when a trunk in view is not observed"});
  }
};

}  // namespace parkmap
