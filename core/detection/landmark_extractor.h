#pragma once
// What the SLAM and map stages need from a scan, whatever the landmarks are (paper, section 4:
// "a variety of SLAM methods can be used"): observations of landmarks of one kind in the
// scan's sensor frame, plus what the studio draws for them. FastSLAM takes vehicle landmarks
// (x, y, theta; core/pipeline/vehicle_extractor.h, the detector of section 3) or point
// landmarks (x, y; tree trunks, tree_extractor.h) through the same LandmarkObservation
// (core/landmark/: shared with SLAM, so detection depends on neither SLAM nor io).
#include <memory>
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/tree_trunk.h"
#include "core/landmark/landmark_kind.h"
#include "core/landmark/observation.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

struct LandmarkExtraction {
  LandmarkKind kind = LandmarkKind::kVehicles;
  // Sensor frame of the scan; `source` indexes `detection->hypotheses` (vehicles) or `trees`.
  std::vector<LandmarkObservation> observations;
  std::shared_ptr<const Detection> detection;  // vehicles: the whole detection; trees: null
  std::vector<TreeTrunk> trees;                // trees: every extracted trunk
};

// One landmark kind's extractor. Not thread-safe (an extractor may keep scratch buffers); one
// per pipeline.
class LandmarkExtractor {
 public:
  virtual ~LandmarkExtractor() = default;
  virtual LandmarkKind kind() const = 0;
  // The size FastSLAM assumes for occlusion, visibility and map conflicts of this kind.
  virtual LandmarkShape shape() const = 0;
  virtual LandmarkExtraction extract(const LaserScan& scan) = 0;
};

}  // namespace parkmap
