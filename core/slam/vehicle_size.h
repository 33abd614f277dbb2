#pragma once
// A vehicle landmark's own size (an addition to the paper's fixed model size, section 3): the
// detector places the centre half the model length behind the seen short side when it cannot
// measure the length, so a 5.2 m car seen from its front end and later from its rear end gives
// centres 0.7 m apart, and FastSLAM would move the robot to explain it. A landmark keeps the
// mean of the lengths (widths) measured in the views that showed both ends (sides); an
// observation anchored at one side with the model size is then re-centred from that side with
// the landmark's size before it is compared or fused.
#include <Eigen/Core>
#include <cmath>

#include "core/landmark/observation.h"
#include "core/slam/landmark.h"

namespace parkmap {

// Whether `ob` changes with the landmark's size; if so, `z` and `noise` are set to it as it
// would have been with that size (sensor frame). No change where the size was measured, no side
// was seen, the landmark has no size yet, or the view is not to be re-centred (ob.recentre).
inline bool size_corrected(const LandmarkObservation& ob, const Landmark& lm, Eigen::Vector3d& z,
                           Eigen::Matrix3d& noise) {
  if (!ob.recentre) return false;
  const bool along = ob.anchor_x != 0 && !ob.length_measured && lm.length_samples > 0;
  const bool across = ob.anchor_y != 0 && !ob.width_measured && lm.width_samples > 0;
  if (!along && !across) return false;
  const double dx = along ? ob.anchor_x * 0.5 * (ob.length_m - lm.length_m) : 0.0;
  const double dy = across ? ob.anchor_y * 0.5 * (ob.width_m - lm.width_m) : 0.0;
  const double c = std::cos(ob.z.z()), s = std::sin(ob.z.z());
  z = ob.z;
  z.x() += c * dx - s * dy;
  z.y() += s * dx + c * dy;
  noise = along && ob.noise_sized(0, 0) > 0.0 ? ob.noise_sized : ob.noise;
  return true;
}

// Adds the sizes `ob` measured to the landmark's means (and squared deviations, Welford).
inline void add_measured_size(Landmark& lm, const LandmarkObservation& ob) {
  if (ob.length_measured && ob.anchor_x != 0) {
    const double d = ob.length_m - lm.length_m;
    lm.length_m += d / static_cast<double>(++lm.length_samples);
    lm.length_m2 += d * (ob.length_m - lm.length_m);
  }
  if (ob.width_measured && ob.anchor_y != 0) {
    const double d = ob.width_m - lm.width_m;
    lm.width_m += d / static_cast<double>(++lm.width_samples);
    lm.width_m2 += d * (ob.width_m - lm.width_m);
  }
}

}  // namespace parkmap
