#pragma once
// Vehicle detection on one laser scan (paper section 3): stage 1 = clustering, split-and-merge
// segments and the pose histogram's local maxima (3.1); stage 2 = edge filtering and vehicle
// support gating (3.2, 3.3).
#include "core/detection/detection.h"
#include "core/detection/gating_options.h"
#include "core/detection/histogram_options.h"
#include "core/detection/pose_histogram_builder.h"
#include "core/detection/structure_options.h"
#include "core/detection/vehicle_model_options.h"
#include "core/scan/beam_endpoints.h"
#include "core/scan/laser_scan.h"
#include "core/scan/segmentation_options.h"

namespace parkmap {

class VehicleDetector {
 public:
  VehicleDetector(const VehicleModelOptions& vehicle, const SegmentationOptions& segmentation,
                  const HistogramOptions& histogram, const GatingOptions& gating,
                  const StructureOptions& structure);

  // Everything is in the scan's sensor frame. Hypotheses are the stage-1 peaks, best score
  // first, each gated by stage 2. Reuses internal buffers: not thread-safe (one detector per
  // thread), but detections of the same scan are identical whatever came before.
  Detection detect(const LaserScan& scan);

  // Also return the filled histogram in Detection::histogram (for the studio; costs a copy of
  // the filled cells). Off by default.
  void set_keep_histogram(bool keep) { keep_histogram_ = keep; }

  const VehicleModelOptions& vehicle() const { return vehicle_; }

 private:
  VehicleModelOptions vehicle_;
  SegmentationOptions segmentation_;
  GatingOptions gating_;
  StructureOptions structure_;
  PoseHistogramBuilder histogram_;
  BeamEndpoints endpoints_;  // the beam directions' table, kept from scan to scan
  bool keep_histogram_ = false;
};

}  // namespace parkmap
