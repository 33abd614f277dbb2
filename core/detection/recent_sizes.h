#pragma once
// Recent measured lengths (issue 19, beyond the paper): a vehicle whose far end one scan shows
// (pose_refinement.h: a length measured up to a true end) keeps that length when the next scans
// see only its near end. Half the herringbone-vans preset's vehicles are vans (5.2-6.4 m), half
// cars (3.5-4.9 m): no single model length places both within 0.4 m from the seen end, and a
// van's 2.0-2.2 m end is measured 1.83-2.0 m wide when its corners round off, as wide as a car's.
// What one scan saw of this very vehicle, a moment ago and placed by the odometry, does.
// Not thread-safe.
#include <deque>
#include <optional>
#include <vector>

#include "core/detection/detection.h"
#include "core/detection/structure_options.h"
#include "core/geometry/oriented_box.h"
#include "core/geometry/pose2.h"

namespace parkmap {

class RecentSizes {
 public:
  explicit RecentSizes(const StructureOptions& options) : options_(options) {}

  // Remembers the accepted hypotheses of `d` (a scan whose sensor is at `sensor_pose`, world)
  // whose length (longer than min_length_m) or width was measured up to a true end (a box
  // within recent_size_end_m and 10 degrees of one remembered is that one measured again: its
  // values join the last 100 of it), and forgets those now farther than context_radius_m from the
  // sensor (and the oldest beyond a bound).
  // min_length_m: the refinement's lower clamp, gating.inner_ratio x the model length; a length
  // "measured" there is none: in a herringbone row a van's side seen between its neighbours
  // seems to end 2-3 m from its seen end (herringbone-vans seed 1: 420 false boxes of 3.6 m
  // when those were remembered too).
  void add(const Detection& d, const Pose2& sensor_pose, double min_length_m);

  struct Sizes {
    std::optional<double> length_m, width_m;  // medians of the measured ones, if any
  };
  // The median remembered length and width of the vehicle `box` (this scan's sensor frame, the
  // sensor at `sensor_pose`) is, over the last views of remembered boxes with the same axis (within
  // 10 degrees), the seen long side's line within recent_size_side_m and the seen end within
  // recent_size_end_m of `box`'s. None when nothing matches, `box` faces the sensor with no end and
  // long side (facing(), context_length.h), or recent_size_end_m is 0 (off).
  Sizes sizes_of(const OrientedBox& box, const Pose2& sensor_pose) const;

  void clear() { boxes_.clear(); }
  bool empty() const { return boxes_.empty(); }
  int size() const { return static_cast<int>(boxes_.size()); }  // remembered boxes

 private:
  StructureOptions options_;
  struct Remembered {
    OrientedBox box;                      // world frame: its latest measured view
    std::vector<double> lengths, widths;  // the last few measured values (metres)
  };
  std::deque<Remembered> boxes_;
};

}  // namespace parkmap
