#include "app/studio/reference_map.h"

#include <filesystem>
#include <stdexcept>

#include "core/io/grid_files.h"
#include "core/io/map_json.h"
#include "core/io/saved_structure_files.h"

namespace parkmap::studio {

ReferenceMap::ReferenceMap(VehicleMap map, std::optional<GridMap> grid, std::string what,
                           std::shared_ptr<const std::vector<Eigen::Vector2d>> structure,
                           std::string structure_from)
    : map_(std::move(map)),
      grid_(std::move(grid)),
      what_(std::move(what)),
      structure_(std::move(structure)),
      structure_from_(std::move(structure_from)) {}

ReferenceMap ReferenceMap::load(const std::string& map_path) {
  VehicleMap map = load_map_file(map_path);
  // Where `parkmap run` puts it (cmd_diff.cpp's rule).
  const std::filesystem::path yaml = std::filesystem::path(map_path).parent_path() / "grid.yaml";
  std::optional<GridMap> grid;
  if (std::filesystem::exists(yaml)) grid = load_grid_files(yaml.string());
  // What `parkmap run --map` localises against (saved_map_args.cpp's rule); a map without it
  // is still compared, in the run's own frame.
  std::shared_ptr<const std::vector<Eigen::Vector2d>> structure;
  std::string from;
  if (auto s = load_saved_structure(map_path); s && !s->points.empty()) {
    structure = std::make_shared<const std::vector<Eigen::Vector2d>>(std::move(s->points));
    from = s->from;
  }
  return ReferenceMap(std::move(map), std::move(grid), map_path, std::move(structure),
                      std::move(from));
}

ReferenceComparison ReferenceMap::compare(const VehicleMap& b, const GridMap* grid_b,
                                          const std::string& what_b) const {
  ReferenceComparison out;
  out.grid_b = grid_b != nullptr;
  // The current map grows from nothing and its first vehicles may be too few to show a common
  // frame: a refusal is the normal state early in a run, not a failure of the studio.
  try {
    auto diff = std::make_shared<MapDiff>(
        diff_maps(map_, grid(), b, grid_b, MapDiffOptions{}, what_, what_b));
    for (int k = 0; k < kChangeKinds; ++k)
      out.changes[static_cast<size_t>(k)] = diff->count(static_cast<Change>(k));
    out.diff = std::move(diff);
  } catch (const std::exception& e) {
    out.diff_error = e.what();
  }
  try {
    // A first: the union of the bays ever used, their state for the last map (B).
    auto bays = std::make_shared<BayLayout>(
        infer_bays({map_, b}, {grid(), grid_b}, BayOptions{}, {what_, what_b}));
    for (const auto& r : bays->rows) {
      out.bays_occupied += r.occupied;
      out.bays_free += r.free;
      out.bays_unknown += r.unknown;
    }
    out.bays = std::move(bays);
  } catch (const std::exception& e) {
    out.bays_error = e.what();
  }
  return out;
}

}  // namespace parkmap::studio
