#pragma once
// The pose histogram of the Bayesian program (paper section 3.1, figs. 2-3).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct HistogramOptions {
  double xy_resolution_m = 0.1;          // cell size in x and y
  double theta_resolution_rad = 0.0349;  // cell size in theta (about 2 degrees; rounded so that
                                         // a whole number of cells spans pi)
  double range_m = 30.0;                 // histogram covers |x|, |y| <= range in the sensor frame
  double sigma_distance_m = 0.08;      // pseudo-gaussian G: spread of the segment's distance normal
                                       // to the side (sets how sharply a vehicle is located)
  double sigma_overhang_m = 0.25;      // G: spread of the segment's overhang beyond the side's
                                       // ends (vehicles longer or wider than the model)
  double sigma_angle_rad = 0.06;       // pseudo-gaussian G: spread of orientation difference
  bool prior_printed_formula = false;  // P(C_i): true = the printed formula, false = the sentence
  double negligible_probability = 0.01;  // eps: P(M_i = 1 | ...) below this counts as "not
                                         // compatible"; the histogram stores log(max(P, eps)/eps)
  double peak_threshold = 3.0;           // log value a local maximum must exceed (log units of
                                         // the histogram above; one perfect length side = 4.27)
  double peak_separation_m = 1.0;        // local maxima closer than this keep only the best
  int max_hypotheses = 40;               // keep at most this many peaks per scan

  template <class V>
  void visit(V& v) {
    v("xy_resolution_m", xy_resolution_m,
      FieldSpec{0.02, 1.0, "m", "histogram cell size in x and y"});
    v("theta_resolution_rad", theta_resolution_rad,
      FieldSpec{0.005, 0.5, "rad", "histogram cell size in theta"});
    v("range_m", range_m,
      FieldSpec{2.0, 100.0, "m", "half-width of the histogram around the sensor"});
    v("sigma_distance_m", sigma_distance_m,
      FieldSpec{0.01, 2.0, "m", "pseudo-gaussian spread of the segment-to-side distance"});
    v("sigma_overhang_m", sigma_overhang_m,
      FieldSpec{0.01, 3.0, "m", "pseudo-gaussian spread of a segment's overhang beyond the side"});
    v("sigma_angle_rad", sigma_angle_rad,
      FieldSpec{0.005, 1.0, "rad", "pseudo-gaussian spread in orientation"});
    v("prior_printed_formula", prior_printed_formula,
      FieldSpec{0, 1, "", "P(C_i) from the printed formula instead of the sentence's ratio"});
    v("negligible_probability", negligible_probability,
      FieldSpec{1e-6, 0.5, "", "segment compatibility below this is negligible (histogram floor)"});
    v("peak_threshold", peak_threshold,
      FieldSpec{0.0, 50.0, "log", "local maxima above this log value are hypotheses"});
    v("peak_separation_m", peak_separation_m,
      FieldSpec{0.0, 10.0, "m", "minimum distance between two stage-1 hypotheses"});
    v("max_hypotheses", max_hypotheses,
      FieldSpec{1, 1000, "", "maximum stage-1 hypotheses per scan"});
  }
};

}  // namespace parkmap
