#pragma once
// The vehicle detector of section 3 as a landmark extractor (landmark_extractor.h): every
// stage-2 accepted hypothesis becomes a vehicle observation (x, y, theta mod pi) with the noise
// of vehicle_slam_observation() (the same model the pipeline uses). The pipeline adds rescued
// hypotheses (4.1) itself, since those depend on the map so far.
#include "core/detection/landmark_extractor.h"
#include "core/detection/vehicle_detector.h"
#include "core/pipeline/params.h"

namespace parkmap {

class VehicleExtractor final : public LandmarkExtractor {
 public:
  explicit VehicleExtractor(const Params& params);
  LandmarkKind kind() const override { return LandmarkKind::kVehicles; }
  LandmarkShape shape() const override {
    return {LandmarkKind::kVehicles, vehicle_.length_m, vehicle_.width_m};
  }
  LandmarkExtraction extract(const LaserScan& scan) override;
  VehicleDetector& detector() { return detector_; }

 private:
  VehicleModelOptions vehicle_;
  SlamOptions slam_;
  VehicleDetector detector_;
};

}  // namespace parkmap
