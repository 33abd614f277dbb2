#include "core/revisit/saved_map_structure.h"

#include <stdexcept>

namespace parkmap {

std::shared_ptr<const SavedMapStructure> saved_map_structure(
    const std::vector<Eigen::Vector2d>& points, const std::optional<Pose2>& initial_pose,
    const ScanMatchOptions& options) {
  if (points.empty())
    throw std::invalid_argument("the saved map has no structure to localise against");
  // Every point is a lone vertex of the outline (a zero-length surface): the distance field
  // measures point-to-point distances, and the points lie a cell apart on the surfaces.
  ScanPoints cells;
  cells.returns = points;
  cells.outline.reserve(points.size());
  for (const Eigen::Vector2d& p : points) cells.outline.push_back({p});
  auto out = std::make_shared<SavedMapStructure>(
      SavedMapStructure{LocalSubmap(options), initial_pose, static_cast<int>(points.size())});
  out->structure.insert(cells, Pose2());
  return out;
}

}  // namespace parkmap
