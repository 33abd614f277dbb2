#include "core/detection/detection.h"

namespace parkmap {

const char* to_string(RejectReason r) {
  switch (r) {
    case RejectReason::kNone:
      return "accepted";
    case RejectReason::kNoSegmentsBetweenBoxes:
      return "no segments between the boxes";
    case RejectReason::kOneSideOnly:
      return "one side only";
    case RejectReason::kSupportBelowThreshold:
      return "support below threshold";
    case RejectReason::kSeenThrough:
      return "seen through";
    case RejectReason::kOverlapsBetter:
      return "overlaps a better hypothesis";
    case RejectReason::kAmbiguous:
      return "ambiguous";
    case RejectReason::kSideContinues:
      return "side continues (structure)";
    case RejectReason::kInsideSeen:
      return "inside seen (structure)";
    case RejectReason::kAttached:
      return "attached to structure";
    case RejectReason::kHiddenEnd:
      return "end hidden by structure";
  }
  return "?";
}

}  // namespace parkmap
