#pragma once
// Map construction for point landmarks (issue 10): the merged landmark groups (map_builder.h,
// section 4) as map trees.
#include <vector>

#include "core/mapping/map_builder.h"
#include "core/mapping/vehicle_map.h"

namespace parkmap {

// Keeps ids, the (x, y) mean and covariance block, and the largest diameter seen (tree
// landmarks carry it in `support`, tree_extractor.h).
std::vector<MapTree> to_map_trees(const std::vector<MergedLandmark>& merged);

}  // namespace parkmap
