#include "widgets/scene/tree_layers.h"

#include <algorithm>

#include "widgets/palette.h"

namespace parkmap {

namespace {
// A circle of diameter d as the 1-sigma ellipse of the covariance (d/2)^2 I.
void add_circle(PolyBuilder& out, const Eigen::Vector2d& centre, double diameter_m, const QColor& c,
                double z) {
  const double r = 0.5 * std::max(diameter_m, kMinDrawnTrunkDiameterM);
  out.add_ellipse(centre, Eigen::Matrix2d::Identity() * r * r, 1.0, c, z, 20);
}
}  // namespace

void add_trunks(PolyBuilder& out, const LandmarkExtraction& extraction, const Pose2& sensor_world,
                double z) {
  const QColor c = palette::trunk();
  const Eigen::Matrix2d rot = sensor_world.rotation();
  for (const TreeTrunk& t : extraction.trees) {
    const Eigen::Vector2d w = sensor_world.transform(t.centre);
    add_circle(out, w, t.diameter_m, c, z);
    out.add_ellipse(w, rot * t.cov * rot.transpose(), 2.0, c, z, 24);
  }
}

void add_map_trees(PolyBuilder& out, const VehicleMap& map, double z) {
  const QColor c = palette::map_vehicle();
  for (const MapTree& t : map.trees) {
    add_circle(out, t.position, t.diameter_m, c, z);
    out.add_ellipse(t.position, t.cov, 2.0, c, z, 24);
  }
}

void add_gps_fixes(PolyBuilder& out, const std::vector<Eigen::Vector2d>& fixes_world, double z) {
  const QColor c = palette::gps();
  for (const auto& p : fixes_world) out.add_point(p, c, z);
}

}  // namespace parkmap
