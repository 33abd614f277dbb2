#pragma once
// Map construction: merging particle hypotheses (4) and rescuing rejected ones (4.1).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct MappingOptions {
  double similarity_threshold = 0.6;  // rescue when min(f, g) exceeds this (eqs. 2-3)
  int min_observations = 2;           // a map vehicle needs this many observations

  template <class V>
  void visit(V& v) {
    v("similarity_threshold", similarity_threshold, FieldSpec{0.0, 1.0, "", "min(f, g) above which a rejected hypothesis is rescued"});
    v("min_observations", min_observations, FieldSpec{1, 1000, "", "observations needed before a vehicle enters the map"});
  }
};

}  // namespace parkmap
