#include "core/revisit/structure_points.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/cell_thinning.h"

namespace parkmap {

std::vector<Eigen::Vector2d> structure_points(const RefinementSteps& steps,
                                              const Trajectory& trajectory, double cell_m) {
  std::vector<Eigen::Vector2d> out;
  CellThinning cells(cell_m);
  for (const auto& step : steps) {
    if (!step->scan_points || step->scan < 0 ||
        static_cast<size_t>(step->scan) >= trajectory.size())
      continue;
    const Pose2& pose = trajectory[static_cast<size_t>(step->scan)].pose;
    const auto add = [&](const Eigen::Vector2d& robot) {
      const Eigen::Vector2d w = pose.transform(robot);
      if (cells.insert(w)) out.push_back(w);
    };
    // The surfaces (the outline's polylines: linked returns, simplified), sampled a cell apart;
    // the raw returns are not kept by the steps.
    for (const SurfacePolyline& line : step->scan_points->outline) {
      if (line.size() == 1) add(line[0]);
      for (size_t k = 1; k < line.size(); ++k) {
        const Eigen::Vector2d a = line[k - 1], d = line[k] - a;
        const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / cell_m)));
        for (int q = 0; q <= n; ++q) add(a + d * (static_cast<double>(q) / n));
      }
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> occupied_cell_centres(const GridMap& grid) {
  std::vector<Eigen::Vector2d> out;
  for (int row = 0; row < grid.rows(); ++row) {
    const uint8_t* px = grid.image.ptr<uint8_t>(row);
    for (int col = 0; col < grid.cols(); ++col)
      if (px[col] == GridMap::kOccupied) out.push_back(grid.centre(col, row));
  }
  return out;
}

}  // namespace parkmap
