#pragma once
// A model-size (4.5 m x 1.8 m) hypothesis at a sensor-frame pose, accepted or rejected (one side
// only), for the tests of what the map does with a scan's detection (rescue, confirmations).
#include "core/detection/detection.h"

namespace parkmap::test {

inline VehicleHypothesis hypothesis(double x, double y, double theta, bool accepted) {
  VehicleHypothesis h;
  h.box = {Pose2(x, y, theta), 4.5, 1.8};
  h.accepted = accepted;
  h.reason = accepted ? RejectReason::kNone : RejectReason::kOneSideOnly;
  return h;
}

}  // namespace parkmap::test
