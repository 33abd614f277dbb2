#pragma once
// Stage 2: edge filtering with inner/outer boxes (3.2) and vehicle support (3.3, eq. 1).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct GatingOptions {
  double inner_ratio = 0.8;          // inner box = vehicle size x this
  double outer_ratio = 1.2;          // outer box = vehicle size x this
  double endpoint_join_m = 0.5;      // grow to segments whose endpoint is this close
  double support_threshold = 0.35;   // eq. 1 support / (L l) must exceed this
  double min_inside_fraction = 0.8;  // a segment is relevant when this share lies between boxes

  template <class V>
  void visit(V& v) {
    v("inner_ratio", inner_ratio,
      FieldSpec{0.1, 1.0, "", "inner gating box size relative to the vehicle"});
    v("outer_ratio", outer_ratio,
      FieldSpec{1.0, 3.0, "", "outer gating box size relative to the vehicle"});
    v("endpoint_join_m", endpoint_join_m,
      FieldSpec{0.0, 3.0, "m", "edge growth: maximum endpoint gap between segments"});
    v("support_threshold", support_threshold,
      FieldSpec{0.0, 2.0, "", "minimum normalised vehicle support (eq. 1)"});
    v("min_inside_fraction", min_inside_fraction,
      FieldSpec{0.0, 1.0, "",
                "edge filtering: share of a segment's length that must lie between the boxes"});
  }
};

}  // namespace parkmap
