#pragma once
// All tunable parameters, one options struct per module. Loaded and saved only by
// core/io/params_json.h; the studio panel and the README table walk the same visit().
#include "core/detection/gating_options.h"
#include "core/detection/histogram_options.h"
#include "core/detection/structure_options.h"
#include "core/detection/tree_options.h"
#include "core/detection/vehicle_model_options.h"
#include "core/graph/loop_closure_options.h"
#include "core/grid/grid_options.h"
#include "core/mapping/mapping_options.h"
#include "core/pipeline/pipeline_options.h"
#include "core/revisit/map_localisation_options.h"
#include "core/scan/segmentation_options.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/slam/slam_options.h"

namespace parkmap {

struct Params {
  VehicleModelOptions vehicle;
  SegmentationOptions segmentation;
  HistogramOptions histogram;
  GatingOptions gating;
  StructureOptions structure;  // structure is not a vehicle (issue 19, beyond the paper)
  SlamOptions slam;
  MappingOptions mapping;
  PipelineOptions pipeline;        // issue 10: the landmark kind
  TreeOptions tree;                // tree-trunk landmarks (issue 10)
  ScanMatchOptions scanmatch;      // laser odometry as the motion (issue 17, slam.motion)
  LoopClosureOptions loop;         // loop closure in the refinement's pose graph (issue 18)
  GridOptions grid;                // the occupancy grid of the static structure (issue 18)
  MapLocalisationOptions revisit;  // a later visit localised in a saved map (issue 20)

  // Calls v.group("name", options) for each module in a fixed order.
  template <class V>
  void visit_groups(V& v) {
    v.group("vehicle", vehicle);
    v.group("segmentation", segmentation);
    v.group("histogram", histogram);
    v.group("gating", gating);
    v.group("structure", structure);
    v.group("slam", slam);
    v.group("mapping", mapping);
    v.group("pipeline", pipeline);
    v.group("tree", tree);
    v.group("scanmatch", scanmatch);
    v.group("loop", loop);
    v.group("grid", grid);
    v.group("revisit", revisit);
  }
};

}  // namespace parkmap
