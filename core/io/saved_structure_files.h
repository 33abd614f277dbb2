#pragma once
// What a saved map's run saw of the car park, read from beside its map.json (issue 20): the
// structure a later visit localises against (`parkmap run --map`, the studio's reference map).
// PREV/structure.csv (structure_csv.h, written by `parkmap run`), else the occupied cells of
// PREV/grid.yaml (a thinner record: core/revisit/structure_points.h).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace parkmap {

struct SavedStructurePoints {
  std::vector<Eigen::Vector2d> points;  // the saved map's world frame
  std::string from;                     // the file read
};

// The structure beside `map_path`; nullopt when neither file is there. Throws InputError or
// IoError naming the file when the one found is malformed or unreadable.
std::optional<SavedStructurePoints> load_saved_structure(const std::string& map_path);

}  // namespace parkmap
