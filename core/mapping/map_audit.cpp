#include "core/mapping/map_audit.h"

#include <algorithm>
#include <cmath>

namespace parkmap {
namespace {

// Whether the segment a-b (box frame) crosses the axis-aligned rectangle |x| <= hl, |y| <= hw
// (Liang-Barsky clipping). A segment that ends inside counts too: the return lies in the core.
bool segment_crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double hl, double hw) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() + hl, hl - a.x(), a.y() + hw, hw - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

OrientedBox audit_core(const OrientedBox& box, const StructureOptions& s) {
  return {box.pose, box.length_m * s.map_core_length_ratio, box.width_m * s.map_core_width_ratio};
}

std::vector<VehicleAudit> audit_vehicles(const std::vector<AuditedVehicle>& vehicles,
                                         const std::vector<AuditScan>& scans,
                                         const StructureOptions& s) {
  std::vector<VehicleAudit> out(vehicles.size());
  if (s.map_max_rays_through < 0 && s.map_max_points_inside < 0) return out;
  std::vector<OrientedBox> cores;
  cores.reserve(vehicles.size());
  for (const AuditedVehicle& v : vehicles) cores.push_back(audit_core(v.box, s));
  const double window = s.map_audit_window_s;
  auto in_window = [&](const AuditedVehicle& v, double t) {
    return window < 0.0 || (t >= v.first_seen_s - window && t <= v.last_seen_s + window);
  };
  const double range = s.map_audit_range_m;
  std::vector<size_t> near;
  for (const AuditScan& scan : scans) {
    if (!scan.points) continue;
    const Eigen::Vector2d sensor = scan.robot.transform(scan.sensor_in_robot);
    near.clear();
    for (size_t j = 0; j < cores.size(); ++j) {
      // A core farther than the range plus its half diagonal holds none of this scan's rays.
      const double reach = range + 0.5 * std::hypot(cores[j].length_m, cores[j].width_m);
      if ((cores[j].pose.translation() - sensor).squaredNorm() <= reach * reach &&
          in_window(vehicles[j], scan.t_s))
        near.push_back(j);
    }
    if (near.empty()) continue;
    for (size_t j : near) {
      const OrientedBox& c = cores[j];
      const double hl = 0.5 * c.length_m, hw = 0.5 * c.width_m;
      const Eigen::Vector2d a = c.pose.inverse_transform(sensor);
      for (const Eigen::Vector2d& p : scan.points->matched) {
        const Eigen::Vector2d w = scan.robot.transform(p);
        if ((w - sensor).squaredNorm() > range * range) continue;
        const Eigen::Vector2d b = c.pose.inverse_transform(w);
        if (std::abs(b.x()) <= hl && std::abs(b.y()) <= hw)
          ++out[j].points_inside;
        else if (segment_crosses(a, b, hl, hw))
          ++out[j].rays_through;
      }
    }
  }
  for (VehicleAudit& a : out) {
    a.keep = !(s.map_max_rays_through >= 0 && a.rays_through > s.map_max_rays_through) &&
             !(s.map_max_points_inside >= 0 && a.points_inside > s.map_max_points_inside);
  }
  return out;
}

}  // namespace parkmap
