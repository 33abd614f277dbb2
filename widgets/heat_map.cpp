#include "widgets/heat_map.h"

#include <algorithm>

#include "widgets/palette.h"

namespace parkmap {

QRect filled_cell_rect(const HistogramSlice& slice, int margin_cells) {
  const HistogramGrid& g = slice.grid;
  int x0 = g.nx, y0 = g.ny, x1 = -1, y1 = -1;
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      if (slice.at(ix, iy) <= 0.0f) continue;
      x0 = std::min(x0, ix);
      x1 = std::max(x1, ix);
      y0 = std::min(y0, iy);
      y1 = std::max(y1, iy);
    }
  }
  if (x1 < 0) return QRect(0, 0, g.nx, g.ny);
  return QRect(QPoint(x0, y0), QPoint(x1, y1))
      .adjusted(-margin_cells, -margin_cells, margin_cells, margin_cells)
      .intersected(QRect(0, 0, g.nx, g.ny));
}

QImage render_heat_map(const HistogramSlice& slice, const QRect& cells, float max_value) {
  QImage img(std::max(1, cells.width()), std::max(1, cells.height()), QImage::Format_RGB32);
  const float vmax = max_value > 0.0f ? max_value : slice.max_value();
  const QRgb bg = palette::background().rgb();
  for (int row = 0; row < img.height(); ++row) {
    const int iy = cells.bottom() - row;  // y up
    auto* line = reinterpret_cast<QRgb*>(img.scanLine(row));
    for (int col = 0; col < img.width(); ++col) {
      const int ix = cells.left() + col;
      const float v = slice.grid.contains(ix, iy) ? slice.at(ix, iy) : 0.0f;
      line[col] = v > 0.0f && vmax > 0.0f ? palette::heat(v / vmax).rgb() : bg;
    }
  }
  return img;
}

}  // namespace parkmap
