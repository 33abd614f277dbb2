#pragma once
// Scene-layer builder for the occupancy grid of the static structure (issue 18 part 4; beyond
// the paper): its occupied cells as points at their centres, under the vehicles. World frame.
#include "core/grid/grid_map.h"
#include "widgets/scene/poly_builder.h"

namespace parkmap {

// One point (palette::grid_occupied) per occupied cell of `grid`, at the cell's centre.
void add_grid(PolyBuilder& out, const GridMap& grid, double z);

}  // namespace parkmap
