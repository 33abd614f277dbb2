#pragma once
// Options of the map exporters (core/io/*_export.h). These are output settings, not method
// parameters, so they are not part of Params (map.json).
#include <memory>
#include <optional>

#include "core/geometry/geodetic.h"
#include "core/grid/grid_map.h"

namespace parkmap {

struct ExportOptions {
  double svg_px_per_m = 10.0;      // SVG user units (px) per metre of the map
  double png_px_per_m = 20.0;      // PNG resolution, pixels per metre
  int png_max_side_px = 20000;     // larger PNGs are refused (InputError): lower png_px_per_m
  double margin_m = 3.0;           // empty border around the drawn content (SVG, PNG)
  bool draw_ids = true;            // vehicle ids as text (SVG; PNG when the car is >= 12 px wide)
  bool draw_tree_ellipses = true;  // 2-sigma ellipse of each tree's position covariance (SVG)
  // GeoJSON: coordinates in WGS84 (lon, lat) when set (RFC 7946), else in the local frame.
  std::optional<GeoOrigin> origin;
  // SVG, PNG: the occupancy grid drawn under everything else when set (core/io/grid_drawing.h).
  std::shared_ptr<const GridMap> grid;
};

}  // namespace parkmap
