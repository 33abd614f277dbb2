#pragma once
// The parts of one laser scan that scan matching uses, in the robot frame: its usable returns,
// a decimated subset to match, and its surfaces as simplified polylines to insert into a submap.
#include <Eigen/Core>
#include <vector>

#include "core/scan/laser_scan.h"
#include "core/scanmatch/scan_match_options.h"

namespace parkmap {

using SurfacePolyline = std::vector<Eigen::Vector2d>;

struct ScanPoints {
  std::vector<Eigen::Vector2d> returns;  // usable returns in beam order, robot frame, metres
  std::vector<Eigen::Vector2d> matched;  // decimated subset of `returns` used for matching
  std::vector<SurfacePolyline> outline;  // surfaces: runs of linked returns, simplified; a lone
                                         // return is a polyline of one vertex
};

// Usable returns are the valid beams with min_range_m <= range < min(max_range_m, the scan's
// own max range), mapped through scan.sensor_in_robot. Consecutive returns are linked (one
// surface) by the adaptive breakpoint test of Borges and Aldon (2004): their gap is below
// link_gap_base_m + r sin(dphi) / sin(link_min_incidence_rad - dphi), the spacing on a surface
// seen at that grazing angle, so a depth jump breaks the surface. A wider gap is still linked
// when the return continues the line of the two before it (a corridor wall far ahead, sampled
// metres apart at grazing incidence). `matched` keeps returns at least point_spacing_m apart in
// beam order and at most max_points of them: near walls are sampled no denser than far ones, so
// they do not dominate the match (Olson 2009, sec. 4). Pure function.
ScanPoints extract_scan_points(const LaserScan& scan, const ScanMatchOptions& options);

// Douglas-Peucker simplification of an open polyline: the result keeps the end vertices and is
// nowhere farther than tolerance_m from the input. Pure function.
SurfacePolyline simplify_polyline(const SurfacePolyline& line, double tolerance_m);

}  // namespace parkmap
