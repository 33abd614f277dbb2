#pragma once
// Test helper: a detection of one accepted hypothesis with a given box (sensor frame) and
// whether its length and width were measured up to true ends.
#include "core/detection/detection.h"

namespace parkmap::test {

inline Detection one_accepted(const OrientedBox& box, bool length_to_end, bool width_to_end) {
  Detection d;
  VehicleHypothesis h;
  h.box = box;
  h.accepted = true;
  h.length_to_end = length_to_end;
  h.width_to_end = width_to_end;
  d.hypotheses.push_back(h);
  return d;
}

}  // namespace parkmap::test
