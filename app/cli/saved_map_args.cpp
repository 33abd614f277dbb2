#include "app/cli/saved_map_args.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/io/diagnostic.h"
#include "core/io/map_json.h"
#include "core/io/saved_structure_files.h"

namespace parkmap::cli {

Pose2 parse_initial_pose(const std::string& text) {
  std::istringstream in(text);
  double v[3];
  char comma = 0;
  const bool ok = (in >> v[0]) && (in >> comma) && comma == ',' && (in >> v[1]) && (in >> comma) &&
                  comma == ',' && (in >> v[2]) && (in >> std::ws).eof();
  if (!ok || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw UsageError("--initial-pose: expected X,Y,THETA (metres, metres, radians), got '" + text +
                     "'");
  return {v[0], v[1], v[2]};
}

std::shared_ptr<const SavedMapStructure> saved_map_from_args(const Args& args,
                                                             const ScanMatchOptions& options) {
  const auto map_path = args.value("map");
  if (!map_path) {
    if (args.value("initial-pose")) throw UsageError("--initial-pose needs --map PREV/map.json");
    return nullptr;
  }
  // The map itself: its format checked (a wrong file is named here, not at the end of the run).
  load_map_file(*map_path);
  // Its structure: structure.csv (what its run saw), else the occupied cells of its grid.
  std::optional<SavedStructurePoints> structure = load_saved_structure(*map_path);
  if (!structure) {
    const std::filesystem::path csv =
        std::filesystem::path(*map_path).parent_path() / "structure.csv";
    throw InputError(csv.string() + ": missing (and no grid.yaml): a saved map is localised " +
                     "against what its run saw, which parkmap run writes beside map.json");
  }
  // Default: the saved map's origin (the same start); "unknown": found by relocalisation.
  std::optional<Pose2> start = Pose2();
  if (const auto v = args.value("initial-pose")) {
    if (*v == "unknown")
      start.reset();
    else
      start = parse_initial_pose(*v);
  }
  try {
    return saved_map_structure(structure->points, start, options);
  } catch (const std::invalid_argument& e) {
    throw InputError(structure->from + ": " + e.what());
  }
}

}  // namespace parkmap::cli
