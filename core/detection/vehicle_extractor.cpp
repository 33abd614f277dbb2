#include "core/detection/vehicle_extractor.h"

#include <cmath>

#include "core/geometry/angle.h"

namespace parkmap {

LandmarkObservation vehicle_observation(const VehicleHypothesis& h, const SlamOptions& o,
                                        double scale, int index) {
  LandmarkObservation ob;
  ob.z = {h.box.pose.x, h.box.pose.y, normalize_axis(h.box.pose.theta)};
  const double sxy =
      scale * (o.obs_sigma_xy_m + o.obs_sigma_xy_per_m * h.box.pose.translation().norm());
  const double sa = scale * o.obs_sigma_along_m;
  const Eigen::Matrix2d r = h.box.pose.rotation();
  ob.noise.setZero();
  ob.noise.topLeftCorner<2, 2>() =
      sxy * sxy * Eigen::Matrix2d::Identity() + sa * sa * r.col(0) * r.col(0).transpose();
  ob.noise(2, 2) = std::pow(scale * o.obs_sigma_theta_rad, 2);
  ob.support = h.support;
  ob.source = index;
  return ob;
}

VehicleExtractor::VehicleExtractor(const Params& p)
    : vehicle_(p.vehicle),
      slam_(p.slam),
      detector_(p.vehicle, p.segmentation, p.histogram, p.gating) {}

LandmarkExtraction VehicleExtractor::extract(const LaserScan& scan) {
  LandmarkExtraction e;
  e.kind = LandmarkKind::kVehicles;
  auto d = std::make_shared<const Detection>(detector_.detect(scan));
  for (size_t i = 0; i < d->hypotheses.size(); ++i) {
    if (d->hypotheses[i].accepted) {
      e.observations.push_back(
          vehicle_observation(d->hypotheses[i], slam_, 1.0, static_cast<int>(i)));
    }
  }
  e.detection = std::move(d);
  return e;
}

}  // namespace parkmap
