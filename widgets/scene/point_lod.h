#pragma once
// Level of detail for large point layers (issue 8: 1 million accumulated scan points must stay
// interactive). While the camera moves, a layer of more than `budget_points` points is drawn
// from a decimated copy: a square grid over the points' bounds, one point per occupied cell
// (the last one added, i.e. the newest and most opaque of the scan history), the cell the
// smallest that keeps the copy within the budget. When the camera stops, the full data is drawn
// again (SceneLayer, VtkView::prepare_render). Pure data: needs no OpenGL context.
#include <vtkSmartPointer.h>

class vtkPolyData;

namespace parkmap {

struct PointLodOptions {
  // Layers with more points than this get a decimated copy for interactive renders. Under
  // llvmpipe (Xvfb) 36 k points render in ~24 ms median, 1 M points in ~1.3 s (issue 8 bench).
  int budget_points = 40000;
};

struct PointLod {
  vtkSmartPointer<vtkPolyData> poly;  // null when no decimation applies
  double cell_m = 0.0;                // grid cell of the decimation
};

// The decimated copy of `poly` (points drawn as vertex cells, optional "colors" point array),
// or a null poly when `poly` has no more than `budget_points` points or also draws lines or
// polygons (a line layer is never that large). Points keep their coordinates, colours and
// drawing order.
PointLod decimate_points(vtkPolyData& poly, int budget_points);

}  // namespace parkmap
