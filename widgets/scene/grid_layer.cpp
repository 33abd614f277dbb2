#include "widgets/scene/grid_layer.h"

#include "widgets/palette.h"

namespace parkmap {

void add_grid(PolyBuilder& out, const GridMap& grid, double z) {
  const QColor c = palette::grid_occupied();
  for (int row = 0; row < grid.rows(); ++row) {
    const uint8_t* p = grid.image.ptr<uint8_t>(row);
    for (int col = 0; col < grid.cols(); ++col)
      if (p[col] == GridMap::kOccupied) out.add_point(grid.centre(col, row), c, z);
  }
}

}  // namespace parkmap
