#pragma once
// Clustering and split-and-merge segmentation (paper section 3, stage 1.1).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct SegmentationOptions {
  double cluster_gap_base_m = 0.15;  // gap threshold at zero range
  double cluster_gap_per_m = 0.08;   // added per metre of range (range-adaptive; grazing views)
  double split_distance_m = 0.08;    // split when a point is farther than this from the chord
  double merge_angle_rad = 0.08;     // merge neighbours whose directions differ less
  double merge_distance_m = 0.06;    // ... and whose joint fit residual stays below
  int min_points = 4;                // minimum points per segment
  double min_length_m = 0.3;         // minimum segment length

  template <class V>
  void visit(V& v) {
    v("cluster_gap_base_m", cluster_gap_base_m,
      FieldSpec{0.01, 2.0, "m", "cluster break distance at zero range"});
    v("cluster_gap_per_m", cluster_gap_per_m,
      FieldSpec{0.0, 0.5, "m/m", "cluster break distance added per metre of range"});
    v("split_distance_m", split_distance_m,
      FieldSpec{0.005, 1.0, "m", "split a segment where a point is farther from its chord"});
    v("merge_angle_rad", merge_angle_rad,
      FieldSpec{0.0, 0.8, "rad", "merge adjacent segments whose directions differ less"});
    v("merge_distance_m", merge_distance_m,
      FieldSpec{0.0, 1.0, "m", "maximum residual of a merged fit"});
    v("min_points", min_points, FieldSpec{2, 100, "", "minimum laser points per segment"});
    v("min_length_m", min_length_m, FieldSpec{0.0, 5.0, "m", "minimum segment length"});
  }
};

}  // namespace parkmap
