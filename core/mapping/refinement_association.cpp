#include "core/mapping/refinement_association.h"

#include <Eigen/LU>

#include "core/geometry/angle.h"

namespace parkmap {

int nearest_vehicle(const Pose2& sensor, const RefinementObservation& ob,
                    const std::vector<Pose2>& vehicles, const std::vector<double>& lengths,
                    double gate_chi2) {
  const Eigen::Matrix3d info = ob.noise.inverse();
  const Eigen::Vector2d w = sensor.transform(ob.z.head<2>());
  double best = gate_chi2;
  int best_j = -1;
  for (size_t j = 0; j < vehicles.size(); ++j) {
    if ((vehicles[j].translation() - w).squaredNorm() > 9.0) continue;  // 3 m
    const Eigen::Vector3d z = j < lengths.size() ? recentred(ob, lengths[j]) : ob.z;
    // The axis is compared modulo pi (a vehicle's axis has no direction).
    const Pose2 local = sensor.between(vehicles[j]);
    const Eigen::Vector3d r(local.x - z.x(), local.y - z.y(), axis_diff(local.theta, z.z()));
    const double d2 = r.dot(info * r);
    if (d2 < best) best = d2, best_j = static_cast<int>(j);
  }
  return best_j;
}

}  // namespace parkmap
