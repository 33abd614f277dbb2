#include "core/mapping/map_audit.h"

#include <algorithm>
#include <cmath>

namespace parkmap {
namespace {

// The part [t0, t1] of the segment a + t (b - a), t in [0, 1] (box frame), within the
// axis-aligned rectangle |x| <= hl, |y| <= hw (Liang-Barsky clipping); false when it misses.
bool clip(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double hl, double hw, double& t0,
          double& t1) {
  t0 = 0.0;
  t1 = 1.0;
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

// Whether the segment a-b crosses the rectangle. A segment that ends inside counts too: the
// return lies in the core.
bool segment_crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double hl, double hw) {
  double t0 = 0.0, t1 = 0.0;
  return clip(a, b, hl, hw, t0, t1);
}

// The length of the segment a-b within the rectangle; 0 when it misses.
double clipped_length(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double hl, double hw) {
  double t0 = 0.0, t1 = 0.0;
  return clip(a, b, hl, hw, t0, t1) ? (t1 - t0) * (b - a).norm() : 0.0;
}

}  // namespace

OrientedBox audit_flank(const OrientedBox& box, Flank flank, const StructureOptions& s) {
  const double hl = 0.5 * box.length_m, hw = 0.5 * box.width_m;
  const double g = s.map_flank_gap_m, d = s.map_flank_depth_m;
  const bool end = flank == Flank::kFront || flank == Flank::kRear;
  const double sign = (flank == Flank::kFront || flank == Flank::kLeft) ? 1.0 : -1.0;
  // Offset of the flank's centre from the box's, and its extent, in the box frame.
  const Eigen::Vector2d offset = end ? Eigen::Vector2d(sign * (hl + g + 0.5 * d), 0.0)
                                     : Eigen::Vector2d(0.0, sign * (hw + g + 0.5 * d));
  const double along = end ? d : std::max(0.1, 2.0 * (hl - g));
  const double across = end ? std::max(0.1, 2.0 * (hw - g)) : d;
  const Eigen::Vector2d centre = box.pose.transform(offset);
  return {Pose2(centre.x(), centre.y(), box.pose.theta), along, across};
}

OrientedBox audit_core(const OrientedBox& box, const StructureOptions& s) {
  return {box.pose, box.length_m * s.map_core_length_ratio, box.width_m * s.map_core_width_ratio};
}

std::vector<VehicleAudit> audit_vehicles(const std::vector<AuditedVehicle>& vehicles,
                                         const std::vector<AuditScan>& scans,
                                         const StructureOptions& s) {
  std::vector<VehicleAudit> out(vehicles.size());
  if (s.map_max_rays_through < 0 && s.map_max_points_inside < 0 && s.map_min_free_flanks <= 0)
    return out;
  const bool flanks = s.map_min_free_flanks > 0;
  std::vector<OrientedBox> cores;
  // The flanks in their vehicle's box frame (the core's: the same pose), where they are
  // axis-aligned: a ray already there is clipped to each without a transform of its own.
  struct Rect {
    Eigen::Vector2d centre;
    double half_length, half_width;
  };
  std::vector<std::array<Rect, 4>> sides;
  cores.reserve(vehicles.size());
  sides.reserve(vehicles.size());
  for (const AuditedVehicle& v : vehicles) {
    cores.push_back(audit_core(v.box, s));
    std::array<Rect, 4>& rects = sides.emplace_back();
    for (Flank f : {Flank::kFront, Flank::kRear, Flank::kLeft, Flank::kRight}) {
      const OrientedBox fl = audit_flank(v.box, f, s);
      rects[static_cast<size_t>(f)] = {v.box.pose.inverse_transform(fl.pose.translation()),
                                       0.5 * fl.length_m, 0.5 * fl.width_m};
    }
  }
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
        if (!flanks) continue;
        for (size_t f = 0; f < 4; ++f) {
          const Rect& r = sides[j][f];
          if (clipped_length(a - r.centre, b - r.centre, r.half_length, r.half_width) >=
              s.map_flank_min_ray_m)
            ++out[j].flank_rays[f];
        }
      }
    }
  }
  for (VehicleAudit& a : out) {
    const int most = *std::max_element(a.flank_rays.begin(), a.flank_rays.end());
    const double need =
        std::max(static_cast<double>(s.map_flank_min_rays), s.map_flank_min_fraction * most);
    for (int n : a.flank_rays) a.free_flanks += n >= need ? 1 : 0;
    // No flank free at all is no evidence (a vehicle seen only from beyond the audit's range).
    const bool walled_in = flanks && a.free_flanks > 0 && a.free_flanks < s.map_min_free_flanks;
    a.keep = !(s.map_max_rays_through >= 0 && a.rays_through > s.map_max_rays_through) &&
             !(s.map_max_points_inside >= 0 && a.points_inside > s.map_max_points_inside) &&
             !walled_in;
  }
  return out;
}

}  // namespace parkmap
