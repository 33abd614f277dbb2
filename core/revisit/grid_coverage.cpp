#include "core/revisit/grid_coverage.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/io/diagnostic.h"

namespace parkmap {

FootprintView footprint_view(const GridMap& grid, const OrientedBox& box, double shrink_m) {
  FootprintView view;
  const double r = grid.resolution_m;
  const double half_l = std::max(0.5 * box.length_m - shrink_m, 0.5 * r);
  const double half_w = std::max(0.5 * box.width_m - shrink_m, 0.5 * r);
  const int nl = std::max(1, static_cast<int>(std::floor(2.0 * half_l / r + 1e-9)));
  const int nw = std::max(1, static_cast<int>(std::floor(2.0 * half_w / r + 1e-9)));
  for (int i = 0; i < nl; ++i) {
    const double u = -half_l + (i + 0.5) * (2.0 * half_l / nl);
    for (int j = 0; j < nw; ++j) {
      const double v = -half_w + (j + 0.5) * (2.0 * half_w / nw);
      switch (grid.at(box.pose.transform({u, v}))) {
        case GridMap::kFree:
          ++view.free;
          break;
        case GridMap::kOccupied:
          ++view.occupied;
          break;
        default:
          ++view.unknown;
      }
    }
  }
  return view;
}

namespace {

// structure_agreement over a's cells in [col0, col1) x [row0, row1), and within radius_m of
// centre when radius_m > 0.
StructureAgreement agreement_in(const GridMap& a, const GridMap& b, double tolerance_m, int col0,
                                int col1, int row0, int row1, const Eigen::Vector2d& centre,
                                double radius_m, const std::vector<OrientedBox>& exclude) {
  StructureAgreement out;
  if (a.image.empty() || b.image.empty()) return out;
  const int reach = static_cast<int>(std::ceil(tolerance_m / b.resolution_m));
  auto occupied_near = [&](const Eigen::Vector2d& p) {
    for (int dx = -reach; dx <= reach; ++dx) {
      for (int dy = -reach; dy <= reach; ++dy) {
        if (b.at(p + b.resolution_m * Eigen::Vector2d(dx, dy)) == GridMap::kOccupied) return true;
      }
    }
    return false;
  };
  for (int row = std::max(0, row0); row < std::min(a.rows(), row1); ++row) {
    const uint8_t* px = a.image.ptr<uint8_t>(row);
    for (int col = std::max(0, col0); col < std::min(a.cols(), col1); ++col) {
      if (px[col] != GridMap::kOccupied) continue;
      const Eigen::Vector2d p = a.centre(col, row);
      if (radius_m > 0.0 && (p - centre).squaredNorm() > radius_m * radius_m) continue;
      if (std::any_of(exclude.begin(), exclude.end(),
                      [&](const OrientedBox& box) { return box.contains(p); })) {
        continue;
      }
      const uint8_t there = b.at(p);
      if (there == GridMap::kUnknown) continue;
      ++out.compared;
      if (there == GridMap::kFree && !occupied_near(p)) ++out.disagree;
    }
  }
  return out;
}

}  // namespace

StructureAgreement structure_agreement(const GridMap& a, const GridMap& b, double tolerance_m,
                                       const std::vector<OrientedBox>& exclude) {
  return agreement_in(a, b, tolerance_m, 0, a.cols(), 0, a.rows(), Eigen::Vector2d::Zero(), 0.0,
                      exclude);
}

std::vector<OrientedBox> vehicle_places(const std::vector<OrientedBox>& vehicles,
                                        const StructureCheckOptions& o) {
  std::vector<OrientedBox> out;
  for (const auto& v : vehicles) {
    out.push_back(
        {v.pose, v.length_m + 2.0 * o.vehicle_margin_m, v.width_m + 2.0 * o.vehicle_margin_m});
  }
  return out;
}

StructureAgreement structure_agreement_near(const GridMap& a, const GridMap& b, double tolerance_m,
                                            const Eigen::Vector2d& centre, double radius_m,
                                            const std::vector<OrientedBox>& exclude) {
  const double r = a.resolution_m;
  const int col0 = static_cast<int>(std::floor((centre.x() - radius_m - a.origin_m.x()) / r));
  const int col1 = static_cast<int>(std::ceil((centre.x() + radius_m - a.origin_m.x()) / r)) + 1;
  // Image rows count from the top (largest y).
  const int row0 =
      a.rows() - 1 - static_cast<int>(std::ceil((centre.y() + radius_m - a.origin_m.y()) / r));
  const int row1 =
      a.rows() - static_cast<int>(std::floor((centre.y() - radius_m - a.origin_m.y()) / r)) + 1;
  return agreement_in(a, b, tolerance_m, col0, col1, row0, row1, centre, radius_m, exclude);
}

namespace {

void refuse_if_disagrees(const StructureAgreement& s, const StructureCheckOptions& o,
                         const std::string& of, const std::string& in) {
  if (s.compared < o.min_cells || s.disagreement() <= o.max_disagreement) return;
  std::ostringstream msg;
  msg << of << " and " << in << " do not show one car park in one frame: "
      << static_cast<int>(std::lround(100.0 * s.disagreement())) << " % of the " << s.compared
      << " occupied grid cells of " << of << " that " << in << " observed are free there (at most "
      << static_cast<int>(std::lround(100.0 * o.max_disagreement)) << " % allowed)";
  throw InputError(msg.str());
}

}  // namespace

void check_same_structure(const GridMap& a, const GridMap& b, const StructureCheckOptions& o,
                          const std::vector<OrientedBox>& places_a,
                          const std::vector<OrientedBox>& places_b, const std::string& what_a,
                          const std::string& what_b, StructureAgreement& a_in_b,
                          StructureAgreement& b_in_a) {
  a_in_b = structure_agreement(a, b, o.tolerance_m, places_a);
  b_in_a = structure_agreement(b, a, o.tolerance_m, places_b);
  refuse_if_disagrees(a_in_b, o, what_a, what_b);
  refuse_if_disagrees(b_in_a, o, what_b, what_a);
}

}  // namespace parkmap
