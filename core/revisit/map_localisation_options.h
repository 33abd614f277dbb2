#pragma once
// A later visit localised in a saved map (issue 20, `parkmap run --map`): the tracking of the
// update steps through the saved structure (map_localisation.h) and the global relocalisation
// of an unknown start (map_relocalisation.h). Metres and radians.
#include "core/geometry/field_spec.h"

namespace parkmap {

struct MapLocalisationOptions {
  // Tracking: the start's uncertainty (the given --initial-pose, or the saved map's origin) ...
  double initial_sigma_m = 0.3;
  double initial_sigma_rad = 0.1;
  // ... and a match is used only when it agrees with the tracked prediction: the Mahalanobis
  // squared distance of the two under their summed covariances within this gate. A repeating
  // structure (bollards, bike stands, a row of cars) can score as well one period off; the
  // prediction, a step of odometry from the last fix, cannot be that far off.
  double gate_chi2 = 16.0;
  // Relocalisation: the steps within this much travel of the first are matched as one ...
  double relocalise_span_m = 15.0;
  // ... accepted with this refined score, and refused when the best pose at least
  // relocalise_separation_m away scores more than relocalise_max_ambiguity x the best.
  double relocalise_min_score = 0.55;
  double relocalise_max_ambiguity = 0.9;
  double relocalise_separation_m = 1.0;

  template <class V>
  void visit(V& v) {
    v("initial_sigma_m", initial_sigma_m,
      FieldSpec{0.01, 10.0, "m", "saved-map tracking: std of the start's position"});
    v("initial_sigma_rad", initial_sigma_rad,
      FieldSpec{0.001, 3.2, "rad", "saved-map tracking: std of the start's heading"});
    v("gate_chi2", gate_chi2,
      FieldSpec{1.0, 1000.0, "",
                "saved-map tracking: Mahalanobis gate of a match on the prediction"});
    v("relocalise_span_m", relocalise_span_m,
      FieldSpec{0.0, 200.0, "m", "relocalisation: travel from the start whose scans are matched"});
    v("relocalise_min_score", relocalise_min_score,
      FieldSpec{0.0, 1.0, "", "relocalisation: refined match score needed"});
    v("relocalise_max_ambiguity", relocalise_max_ambiguity,
      FieldSpec{0.0, 1.0, "",
                "relocalisation: refused when an alternative scores this share of the best"});
    v("relocalise_separation_m", relocalise_separation_m,
      FieldSpec{0.0, 50.0, "m",
                "relocalisation: alternatives this far from the best are told apart"});
  }
};

}  // namespace parkmap
