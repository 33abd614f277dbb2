#pragma once
// Tree-trunk landmarks (issue 10), after Guivant & Nebot's Victoria Park extractor: a trunk is a
// small convex cluster of consecutive returns standing in front of what lies beside it:
//   1. clusters: consecutive valid beams whose ranges differ by less than cluster_gap_m (+ per m);
//   2. a candidate has min_beams..max_beams returns, lies within min..max_range_m, is not cut
//      by the field of view, and both neighbouring beams are min_depth_step_m farther (or have
//      no return): the object is in front, not part of a longer surface;
//   3. a circle is fitted (circle_fit below): the diameter from the angular width, the centre
//      behind the visible arc; flat or concave clusters leave a residual above max_fit_rms_m,
//      diameters outside min..max_diameter_m are dropped;
//   4. the observation noise of the centre is polar: sigma_range_m + sigma_range_per_m * range
//      along the beam, range * sigma_bearing_rad across it.
#include <vector>

#include "core/detection/landmark_extractor.h"
#include "core/detection/tree_options.h"
#include "core/detection/tree_trunk.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

// Steps 1-4 on one scan. Pure; sensor frame.
std::vector<TreeTrunk> extract_tree_trunks(const LaserScan& scan, const TreeOptions& options);

// Step 3 for the returns of beams first..last (inclusive, all valid): a circle whose diameter
// is the arc's chord plus one beam spacing (the true edges lie up to half a beam beyond the
// outer returns), centred behind the arc by a least-squares fit of the centre; with six or
// more returns the radius is fitted too (geometric fit), so that flat or concave clusters show
// as a huge radius or a centre in front. Returns the trunk without its noise (cov left as is).
TreeTrunk fit_trunk_circle(const LaserScan& scan, int first, int last);

// The trunks of a scan as point-landmark observations (z = centre, noise = trunk.cov,
// support = the diameter in m, which the landmark keeps as its largest seen).
class TreeExtractor final : public LandmarkExtractor {
 public:
  explicit TreeExtractor(const TreeOptions& options) : options_(options) {}
  LandmarkKind kind() const override { return LandmarkKind::kTrees; }
  LandmarkShape shape() const override {
    return {LandmarkKind::kTrees, options_.footprint_m, options_.footprint_m};
  }
  LandmarkExtraction extract(const LaserScan& scan) override;

 private:
  TreeOptions options_;
};

}  // namespace parkmap
