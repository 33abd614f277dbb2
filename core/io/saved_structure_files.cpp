#include "core/io/saved_structure_files.h"

#include <filesystem>

#include "core/io/grid_files.h"
#include "core/io/structure_csv.h"
#include "core/revisit/structure_points.h"

namespace parkmap {

std::optional<SavedStructurePoints> load_saved_structure(const std::string& map_path) {
  const std::filesystem::path folder = std::filesystem::path(map_path).parent_path();
  const std::filesystem::path csv = folder / "structure.csv", grid = folder / "grid.yaml";
  if (std::filesystem::exists(csv))
    return SavedStructurePoints{load_structure_csv(csv.string()), csv.string()};
  if (std::filesystem::exists(grid))
    return SavedStructurePoints{occupied_cell_centres(load_grid_files(grid.string())),
                                grid.string()};
  return std::nullopt;
}

}  // namespace parkmap
