#pragma once
// The occupancy grid (core/grid/grid_map.h) drawn under the vehicles of map.png and map.svg
// (ExportOptions::grid): free cells export_style::kGridFree, occupied kGridOccupied, unknown
// kGridUnknown, over the grid's rectangle only, one grid cell per cell (nearest, no smoothing).
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "core/grid/grid_map.h"
#include "core/io/export_options.h"
#include "core/io/map_extent.h"

namespace parkmap {

// What map.svg and map.png show: map_extent() of the map and the scan points, grown to hold
// options.grid's rectangle when there is a grid.
MapExtent drawn_extent(const VehicleMap& map, const std::vector<Eigen::Vector2d>& scan_points,
                       const ExportOptions& options);

// Paints the grid into `image` (CV_8UC3, BGR) laid out by `px`: each pixel whose centre lies
// in the grid takes its cell's colour; the others are left as they are.
void draw_grid(cv::Mat& image, const PixelMapping& px, const GridMap& grid);

// An SVG <image id="grid"> of the grid in the exporter's pixels: the coloured grid as an
// embedded PNG (an xlink:href data: URI, which SVG 1.1 renderers read too), one image pixel
// per cell, scaled without smoothing.
std::string grid_svg_element(const PixelMapping& px, const GridMap& grid);

}  // namespace parkmap
