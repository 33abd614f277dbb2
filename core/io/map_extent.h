#pragma once
// The rectangle of the world frame that a drawn map (SVG, PNG) shows, and the conversion from
// world metres (y up) to image pixels (y down) shared by the vector and raster exporters.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mapping/vehicle_map.h"

namespace parkmap {

struct MapExtent {
  double min_x_m = -10.0, min_y_m = -10.0, max_x_m = 10.0, max_y_m = 10.0;
  double width_m() const { return max_x_m - min_x_m; }
  double height_m() const { return max_y_m - min_y_m; }
};

// Bounding box of the vehicle corners, the tree discs (centre +- diameter / 2), the trajectory,
// the scan points and the world origin (the axes are drawn there), grown by margin_m on every
// side. An empty map gives the 20 m square around the origin grown by the margin.
MapExtent map_extent(const VehicleMap& map, const std::vector<Eigen::Vector2d>& scan_points,
                     double margin_m);

// World metres -> image pixels for an image of the extent at px_per_m: x right, y down, the
// extent's top-left corner at pixel (0, 0).
struct PixelMapping {
  MapExtent extent;
  double px_per_m = 10.0;
  Eigen::Vector2d to_px(const Eigen::Vector2d& w) const {
    return {(w.x() - extent.min_x_m) * px_per_m, (extent.max_y_m - w.y()) * px_per_m};
  }
  double width_px() const { return extent.width_m() * px_per_m; }
  double height_px() const { return extent.height_m() * px_per_m; }
};

// The largest 1, 2 or 5 x 10^k metres not above max_m (scale bar length); max_m > 0.
double nice_length_m(double max_m);

// A length as a short label without unit ("0.5", "20"), locale-independent.
std::string length_label(double m);

}  // namespace parkmap
