#pragma once
// Considering previous hypotheses (paper, section 4.1): "Hypotheses that failed gating can be
// checked against previously accepted hypotheses. A current hypothesis that is very similar in
// position and angle with a previously accepted hypothesis can be taken to be a positive
// hypothesis by virtue of being previously accepted." Similar: min(f, g) > threshold (eqs. 2-3).
#include <vector>

#include "core/detection/detection.h"
#include "core/geometry/oriented_box.h"

namespace parkmap {

// A previously accepted vehicle, expressed in the current scan's sensor frame.
struct AcceptedVehicle {
  int id = -1;
  OrientedBox box;
};

struct Rescue {
  int hypothesis = -1;  // index into Detection::hypotheses (a stage-2 rejected one)
  int id = -1;          // the accepted vehicle it is taken to be
  double similarity = 0.0;
};

// For every rejected hypothesis of `detection`, the most similar accepted vehicle when
// min(f, g) > threshold. Each accepted vehicle rescues at most one hypothesis (the most
// similar), and hypotheses overlapping an accepted one of this scan are not rescued (they are
// the same vehicle seen twice). Sensor frame throughout. Result in hypothesis order.
std::vector<Rescue> rescue_rejected(const Detection& detection,
                                    const std::vector<AcceptedVehicle>& accepted, double threshold);

}  // namespace parkmap
