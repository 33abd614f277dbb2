#include "core/pipeline/vehicle_extractor.h"

#include "core/pipeline/vehicle_slam_observation.h"

namespace parkmap {

VehicleExtractor::VehicleExtractor(const Params& p)
    : vehicle_(p.vehicle),
      slam_(p.slam),
      detector_(p.vehicle, p.segmentation, p.histogram, p.gating, p.structure) {}

LandmarkExtraction VehicleExtractor::extract(const LaserScan& scan) {
  LandmarkExtraction e;
  e.kind = LandmarkKind::kVehicles;
  auto d = std::make_shared<const Detection>(detector_.detect(scan));
  for (size_t i = 0; i < d->hypotheses.size(); ++i) {
    if (d->hypotheses[i].accepted) {
      e.observations.push_back(
          vehicle_slam_observation(d->hypotheses[i], static_cast<int>(i), 1.0, slam_, vehicle_));
    }
  }
  e.detection = std::move(d);
  return e;
}

}  // namespace parkmap
