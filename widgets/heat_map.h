#pragma once
// Rendering of a pose-histogram slice (paper figs. 2-3) as an image: one pixel per cell,
// palette::heat of the value normalised by the slice maximum, empty cells in the background
// colour, y up. Pure (QImage only): usable without a display.
#include <QImage>
#include <QRect>

#include "core/detection/pose_histogram.h"

namespace parkmap {

// The cells worth showing: the bounding box of non-empty cells grown by `margin_cells`, or the
// whole grid when the slice is empty. In cell indices (x = ix, y = iy).
QRect filled_cell_rect(const HistogramSlice& slice, int margin_cells = 10);

// The cells of `cells` as an image of cells.width() x cells.height() pixels; image row 0 is the
// highest iy. `max_value` <= 0 means the slice's own maximum.
QImage render_heat_map(const HistogramSlice& slice, const QRect& cells, float max_value = 0.0f);

}  // namespace parkmap
