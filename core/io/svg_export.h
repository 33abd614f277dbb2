#pragma once
// map.svg: the map drawn top-down with y up (the world frame's y axis points up the page).
// Content, back to front: background, scan points (optional, grey), the trajectory polyline
// (id "trajectory"), one group per vehicle (id "vehicle-<id>": a <rect> of the vehicle's size
// rotated to its axis, and its id as text), the trees when the map has any (issue 10: a group
// "tree-uncertainty" of dashed 2-sigma ellipses of the position covariance, ids
// "tree-<id>-2sigma", unless ExportOptions::draw_tree_ellipses is off; then a group "trees" of
// one <circle id="tree-<id>"> per tree at its centre, radius = diameter_m / 2 in pixels but at
// least export_style::kTreeMinRadiusPx), the world axes at the origin (x red, y green),
// coordinate ticks along the left and bottom edges, and a scale bar (bottom right). The <title>
// counts the vehicles, or the trees ("505 trees") when there are trees.
// SVG user units are pixels: world (x, y) -> ((x - min_x) * s, (max_y - y) * s) with
// s = ExportOptions::svg_px_per_m and the extent from map_extent().
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/export_options.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

// The SVG document. scan_points are world-frame points (may be empty); they are thinned to one
// per max(5 cm, 1 px) cell, which does not change the picture.
std::string map_to_svg(const VehicleMap& map, const std::vector<Eigen::Vector2d>& scan_points,
                       const ExportOptions& options = {});
// Atomic file write (core/io/atomic_file.h); throws IoError naming the path on failure.
void export_svg(const std::string& path, const VehicleMap& map,
                const std::vector<Eigen::Vector2d>& scan_points, const ExportOptions& options = {});

}  // namespace parkmap
