#pragma once
// An occupancy grid (core/grid/grid_map.h) as ROS map_server reads it: an image (8-bit grey
// PNG, 254 free, 0 occupied, 205 unknown, row 0 at the top) and a YAML file
//   image: grid.png
//   resolution: 0.05
//   origin: [x, y, 0.0]      # the image's lower-left corner in the map frame, metres, yaw
//   negate: 0
//   occupied_thresh: 0.65
//   free_thresh: 0.196
//   mode: trinary
// The image is trinary, so the thresholds are map_server's defaults: a reader with them gets
// back exactly the three classes.
#include <string>
#include <vector>

#include "core/grid/grid_map.h"

namespace parkmap {

// Writes the image beside `yaml_path` (same folder and stem, ".png"), then the YAML, each
// atomically (core/io/atomic_file.h). Returns both paths, the image's first; throws IoError
// naming the path on failure.
std::vector<std::string> save_grid_files(const std::string& yaml_path, const GridMap& grid);

// Reads a map_server YAML (keys image, resolution, origin required; negate, occupied_thresh,
// free_thresh, mode optional with map_server's defaults; other keys ignored) and its image (a
// path relative to the YAML's folder unless absolute; grey or colour, 8 bits, colours averaged
// as map_server does), each pixel classified as map_server does: occupancy p = (255 - v) / 255
// (v / 255 when negate), occupied above occupied_thresh, free below free_thresh, else unknown.
// A yaw in the origin other than 0 and mode raw are refused. Throws InputError naming the file
// (and the line, in the YAML) when one is missing, unreadable or malformed.
GridMap load_grid_files(const std::string& yaml_path);

}  // namespace parkmap
