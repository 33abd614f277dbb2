#pragma once
// Pipeline-wide choices (issue 10).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct PipelineOptions {
  // Which landmarks the pipeline extracts and maps: 0 vehicles (section 3's detector), 1 tree
  // trunks (core/detection/tree_extractor.h), -1 what the source suggests (Victoria Park:
  // trees; resolved by the caller that knows the source, vehicles otherwise).
  int landmarks = -1;

  template <class V>
  void visit(V& v) {
    v("landmarks", landmarks,
      FieldSpec{
          -1, 1, "",
          "landmarks: 0 vehicles, 1 tree trunks, -1 what the source suggests (else vehicles)"});
  }
};

}  // namespace parkmap
