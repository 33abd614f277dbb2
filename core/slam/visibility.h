#pragma once
// Whether a landmark should have been detected in a scan, for negative evidence (paper,
// section 4: "by making more observations ... wrongly made vehicle hypotheses can be removed").
// A landmark is expected in view when its whole angular extent lies inside the scanner's field
// of view, it is within range, and it is not hidden: neither the scan's own beams across its
// extent (anything nearer, vehicles included) nor a nearer landmark cover it.
#include <vector>

#include "core/geometry/oriented_box.h"
#include "core/scan/laser_scan.h"

namespace parkmap {

// A landmark's footprint as the sensor sees it (sensor frame).
struct AngularExtent {
  double bearing_lo_rad = 0.0;  // bearings of its extreme corners, lo <= hi (no wrap: the
  double bearing_hi_rad = 0.0;  // sensor is outside the box)
  double near_m = 0.0;          // distance from the sensor to the nearest point of the box
  double centre_range_m = 0.0;
};

// Extent of `box` (sensor frame). A box containing the sensor spans the whole circle.
AngularExtent angular_extent(const OrientedBox& box);

// Fraction of the beams across `e` that would reach the landmark: a beam is blocked when it
// returned a range shorter than e.near_m - margin_m, or lies inside a nearer extent of
// `nearer`. 0 when no beam falls inside the extent or it leaves the field of view.
double unobstructed_fraction(const LaserScan& scan, const AngularExtent& e,
                             const std::vector<AngularExtent>& nearer, double margin_m);

}  // namespace parkmap
