#pragma once
// The assumed vehicle size: the a priori knowledge pi_f of the paper (section 3).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct VehicleModelOptions {
  double length_m = 4.5;  // L
  double width_m = 1.8;   // l

  template <class V>
  void visit(V& v) {
    v("length_m", length_m, FieldSpec{2.0, 12.0, "m", "assumed vehicle length L"});
    v("width_m", width_m, FieldSpec{1.0, 4.0, "m", "assumed vehicle width l"});
  }
};

}  // namespace parkmap
