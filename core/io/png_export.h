#pragma once
// map.png: the same top-down picture as map.svg (core/io/svg_export.h), rasterised at a chosen
// resolution with OpenCV. Pixel (u, v) covers world x in [min_x + u / s, min_x + (u + 1) / s)
// and y in (max_y - (v + 1) / s, max_y - v / s] for s = ExportOptions::png_px_per_m and the
// extent from map_extent(); the PNG's size is ceil(extent * s). Vehicles are filled with
// export_style::kVehicleFill and outlined, ids drawn when a car is at least 12 px wide. Trees
// are discs filled with export_style::kTreeFill and outlined with kTreeStroke, radius
// diameter_m / 2 but at least kTreeMinRadiusPx (the 2-sigma ellipses are SVG only).
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "core/io/export_options.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

// The image (CV_8UC3, BGR). Throws InputError when png_px_per_m is not positive or the image
// would exceed png_max_side_px on a side.
cv::Mat render_map_image(const VehicleMap& map, const std::vector<Eigen::Vector2d>& scan_points,
                         const ExportOptions& options = {});
// Encodes an image as PNG and writes it atomically (core/io/atomic_file.h); throws IoError
// naming the path on failure.
void save_png_image(const std::string& path, const cv::Mat& image);
// Renders, encodes as PNG and writes atomically (core/io/atomic_file.h); throws IoError naming
// the path on a write failure.
void export_png(const std::string& path, const VehicleMap& map,
                const std::vector<Eigen::Vector2d>& scan_points, const ExportOptions& options = {});

}  // namespace parkmap
