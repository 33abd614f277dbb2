#include "widgets/scene/point_lod.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <algorithm>
#include <cmath>
#include <vector>

namespace parkmap {

namespace {

// Cell index of every point on a grid of `cell_m` anchored at the bounds' low corner, and the
// number of occupied cells; `last` holds, per cell, the last point falling in it (-1: empty).
int bin(const std::vector<float>& xy, const double* bounds, double cell_m, int nx, int ny,
        std::vector<int>& last) {
  last.assign(static_cast<size_t>(nx) * static_cast<size_t>(ny), -1);
  int occupied = 0;
  const size_t n = xy.size() / 2;
  for (size_t i = 0; i < n; ++i) {
    const int cx = std::min(nx - 1, static_cast<int>((xy[2 * i] - bounds[0]) / cell_m));
    const int cy = std::min(ny - 1, static_cast<int>((xy[2 * i + 1] - bounds[2]) / cell_m));
    int& slot = last[static_cast<size_t>(cy) * static_cast<size_t>(nx) + static_cast<size_t>(cx)];
    if (slot < 0) ++occupied;
    slot = static_cast<int>(i);
  }
  return occupied;
}

}  // namespace

PointLod decimate_points(vtkPolyData& poly, int budget_points) {
  PointLod out;
  const vtkIdType n = poly.GetNumberOfPoints();
  if (budget_points < 1 || n <= budget_points || poly.GetNumberOfLines() > 0 ||
      poly.GetNumberOfPolys() > 0 || poly.GetNumberOfStrips() > 0) {
    return out;
  }
  double bounds[6];
  poly.GetPoints()->GetBounds(bounds);
  const double w = std::max(bounds[1] - bounds[0], 1e-6);
  const double h = std::max(bounds[3] - bounds[2], 1e-6);
  std::vector<float> xy(static_cast<size_t>(2 * n));
  vtkPoints* pts = poly.GetPoints();
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    pts->GetPoint(i, p);
    xy[static_cast<size_t>(2 * i)] = static_cast<float>(p[0]);
    xy[static_cast<size_t>(2 * i + 1)] = static_cast<float>(p[1]);
  }
  // Start from the cell that gives `budget` cells over the bounds; grow it until the occupied
  // cells fit (clustered points occupy fewer cells, so the first try usually fits).
  double cell = std::sqrt(w * h / budget_points);
  std::vector<int> last;
  for (;;) {
    const int nx = std::max(1, static_cast<int>(std::ceil(w / cell)));
    const int ny = std::max(1, static_cast<int>(std::ceil(h / cell)));
    if (bin(xy, bounds, cell, nx, ny, last) <= budget_points) break;
    cell *= 1.05;
  }
  std::vector<int> keep;
  for (const int i : last) {
    if (i >= 0) keep.push_back(i);
  }
  std::sort(keep.begin(), keep.end());  // the drawing order of the full data
  const auto m = static_cast<vtkIdType>(keep.size());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(m);
  auto* src_colors = vtkUnsignedCharArray::SafeDownCast(poly.GetPointData()->GetScalars());
  vtkSmartPointer<vtkUnsignedCharArray> colors;
  if (src_colors) {
    colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors->SetName(src_colors->GetName());
    colors->SetNumberOfComponents(src_colors->GetNumberOfComponents());
    colors->SetNumberOfTuples(m);
  }
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->SetNumberOfTuples(m + 1);
  connectivity->SetNumberOfTuples(m);
  for (vtkIdType k = 0; k < m; ++k) {
    const vtkIdType src = keep[static_cast<size_t>(k)];
    double p[3];
    pts->GetPoint(src, p);
    points->SetPoint(k, p);
    if (colors) colors->SetTuple(k, src, src_colors);
    offsets->SetValue(k, k);
    connectivity->SetValue(k, k);
  }
  offsets->SetValue(m, m);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  verts->SetData(offsets, connectivity);
  out.poly = vtkSmartPointer<vtkPolyData>::New();
  out.poly->SetPoints(points);
  out.poly->SetVerts(verts);
  if (colors) out.poly->GetPointData()->SetScalars(colors);
  out.cell_m = cell;
  return out;
}

}  // namespace parkmap
