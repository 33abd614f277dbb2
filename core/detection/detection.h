#pragma once
// The result of vehicle detection on one scan (paper section 3): everything the studio draws.
// All geometry is in the sensor frame of the scan (x forward, y left), metres and radians.
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/geometry/segment.h"

namespace parkmap {

class PoseHistogram;  // core/detection/pose_histogram.h

// A run of consecutive beams grouped by the distance criterion (stage 1.1).
struct Cluster {
  int first_beam = 0;  // inclusive
  int last_beam = 0;   // inclusive
};

// Why stage 2 rejected a hypothesis (sections 3.2-3.3).
enum class RejectReason {
  kNone,                    // accepted
  kNoSegmentsBetweenBoxes,  // edge filtering kept nothing between the inner and outer box
  kOneSideOnly,             // the kept segments cover one side of the vehicle only
  kSupportBelowThreshold,   // eq. 1 support too small
  kSeenThrough,             // beams end inside or pass through the vehicle (free-space check)
  kOverlapsBetter,          // overlaps an accepted hypothesis that explains the scan better
  kAmbiguous,               // another reading of the same segments is as good (conservative)
  // Structure (issue 19, beyond the paper):
  kSideContinues,  // the scan continues a side's line well beyond the box: a wall or corner
  kInsideSeen,     // recent scans saw points inside the box: a thin object seen from both sides
  kAttached,       // a side runs on without a gap into a long surface: a porch, an annex
  kHiddenEnd,      // a side's unseen rest is hidden by a surface touching it: a door recess
};
const char* to_string(RejectReason r);
// Whether `r` is one of the structure rejections (issue 19).
inline bool is_structure(RejectReason r) {
  return r == RejectReason::kSideContinues || r == RejectReason::kInsideSeen ||
         r == RejectReason::kAttached || r == RejectReason::kHiddenEnd;
}

struct VehicleHypothesis {
  OrientedBox box;        // the vehicle estimate (pose = centre + long axis): the histogram peak
                          // with the model size, refined in stage 2 when it passes the support
  Pose2 peak_pose;        // the histogram cell of the peak (stage 1)
  double score = 0.0;     // log value of the histogram peak (stage 1)
  OrientedBox inner_box;  // gating boxes (3.2), same pose as `box`
  OrientedBox outer_box;
  std::vector<int> filtered_segments;    // indices into Detection::segments kept by 3.2
  std::vector<Segment> filtered_pieces;  // their parts between the boxes, used by eq. 1
  double support = 0.0;                  // eq. 1 normalised by L * l
  double unconnected_m = 0.0;  // 3.2: length of relevant segments the growth did not reach
  int beams_through = -1;      // free-space check: valid beams into the shrunk box (-1: not run)
  int no_return_beams = -1;    // ... and no-echo beams within its bearings (-1: not run)
  double side_continuation_m = 0.0;  // structure: longest continuation of a side beyond the
                                     // outer box (side_continuation.h; 0 when not run)
  int points_inside = -1;     // structure: accumulated points inside the shrunk box (-1: not run)
  double attached_m = 0.0;    // structure: length of a surface a side runs on into (0: none)
  int attached_segment = -1;  // ... the segment of that surface (-1: none)
  bool attached_behind = false;  // ... it runs along the box's far long side
  bool centre_in_view = true;    // the box centre's bearing lies within the scan's field of view
  // The refinement measured the box's length (width) up to a true far end (pose_refinement.h);
  // a size that differs from the model without it is a lower bound (a far end not seen).
  bool length_to_end = false;
  bool width_to_end = false;
  bool recent_length = false;  // the length is one recent scans measured (recent_sizes.h)
  bool accepted = false;       // passed stage 2
  RejectReason reason = RejectReason::kNone;
};

struct Detection {
  double t_s = 0.0;
  std::vector<Cluster> clusters;
  std::vector<int> beam_cluster;  // per beam: cluster index, -1 for invalid/unclustered
  std::vector<Segment> segments;
  std::vector<VehicleHypothesis> hypotheses;       // stage-1 peaks, best score first
  std::shared_ptr<const PoseHistogram> histogram;  // for inspection (studio); may be null

  int accepted_count() const {
    int n = 0;
    for (const auto& h : hypotheses) n += h.accepted ? 1 : 0;
    return n;
  }
};

}  // namespace parkmap
