#pragma once
// A contact sheet of a map for review by eye (`parkmap inspect`): one square tile per map
// vehicle, in id order, row by row in a grid under a title band.
//
// Tile k (0-based, in id order) covers columns [c * tile_px, (c + 1) * tile_px) and rows
// [title_px + r * tile_px, title_px + (r + 1) * tile_px) with c = k % columns, r = k / columns.
// It shows the vehicle frame: the vehicle's centre at the tile centre (continuous pixel
// coordinate tile_px / 2 on both axes), its long axis (+x) to the right and +y up, at
// s = tile_px / (2 * radius_m) pixels per metre. A point at (x, y) in the vehicle frame falls in
// the pixel (floor(tile_px / 2 + x * s), floor(tile_px / 2 - y * s)) of the tile. Drawn, in
// order: the vehicle's box (length_m x width_m) filled and outlined, the scan points within
// radius_m of the centre as dots, a caption band at the top (id, class, observations, support,
// length x width) and, optionally, a scale bar on a background patch at the bottom left.
// With no vehicles the sheet is the title band over one tile reading "no vehicles".
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "core/io/export_style.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

// Colours: background, box fill and stroke and text from export_style; scan points in this.
inline constexpr export_style::Rgb kContactSheetPoint{40, 40, 40};

struct ContactSheetOptions {
  int tile_px = 200;      // side of each square tile, pixels, in [64, 4096]
  int columns = 0;        // tiles per row; 0: ceil(sqrt(vehicles)); never more than vehicles
  double radius_m = 6.0;  // metres, in (0, 1000]: the tile spans [-radius_m, radius_m] on both
                          // axes around the vehicle; points within radius_m are drawn
  int title_px = 32;      // height of the title band at the top, pixels, in [16, 1024]
  int dot_radius_px = 1;  // a scan point: a square of 2 r + 1 pixels around its pixel; [0, 16]
  bool scale_bar = true;  // a 1 m or 2 m bar (whichever is at most a quarter of the tile)
  std::string log_name;   // title: "<log_name>: N vehicles"; empty: the map's source_log
};

// The number of tile columns and rows for `vehicles` tiles (at least one of each: the empty
// sheet has one tile).
cv::Size contact_sheet_grid(size_t vehicles, const ContactSheetOptions& options = {});

// The sheet (CV_8UC3, BGR), columns * tile_px wide and title_px + rows * tile_px high.
// `points` are world-frame scan points (core/io/scan_points_export.h). `classes[i]` is the class
// of map.vehicles[i] ("car", "van", ...); a missing or empty entry reads "unknown". Throws
// InputError when an option is out of range.
cv::Mat render_contact_sheet(const VehicleMap& map, const std::vector<Eigen::Vector2d>& points,
                             const std::vector<std::string>& classes = {},
                             const ContactSheetOptions& options = {});

// One vehicle's tile alone (CV_8UC3, BGR, tile_px x tile_px): the same pixels as its tile in
// render_contact_sheet, with the class from vehicle.size_class (the studio's map carries it;
// map.json's readers pass `classes` to the sheet). Only tile_px, radius_m, dot_radius_px and
// scale_bar apply. `points`: world frame. Throws InputError when an option is out of range.
cv::Mat render_contact_tile(const MapVehicle& vehicle, const std::vector<Eigen::Vector2d>& points,
                            const ContactSheetOptions& options = {});

}  // namespace parkmap
