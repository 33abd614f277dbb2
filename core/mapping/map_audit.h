#pragma once
// Map-level audit of the vehicles (issue 19, beyond the paper): after the refinement every
// scan of the run is placed by the refined path, and a map vehicle is checked against all of
// them, from every viewpoint the run had, where the per-scan checks saw one scan (free_space.h)
// or the last few (inside_seen.h). A parked vehicle blocks every beam: no beam from anywhere may
// cross its core, and no return may lie in it. Structure taken for a vehicle (a wall's end, a
// room's corner, a doorway, a bench seen from both sides) is crossed or seen into from
// somewhere else on the run.
#include <array>
#include <memory>
#include <vector>

#include "core/detection/structure_options.h"
#include "core/geometry/oriented_box.h"
#include "core/geometry/pose2.h"
#include "core/scanmatch/scan_points.h"

namespace parkmap {

// One scan as the audit sees it: its matched points (robot frame, ScanPoints::matched), the
// sensor's position in the robot frame (the rays' origin) and the refined robot pose (world).
struct AuditScan {
  std::shared_ptr<const ScanPoints> points;  // null: the scan is skipped
  Eigen::Vector2d sensor_in_robot = Eigen::Vector2d::Zero();
  Pose2 robot;
  double t_s = 0.0;  // the scan's time
};

// A map vehicle as the audit sees it: its box (world frame) and when it was observed.
struct AuditedVehicle {
  OrientedBox box;
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;
};

// The four flanks of a vehicle's box, in the order of VehicleAudit::flank_rays.
enum class Flank { kFront, kRear, kLeft, kRight };

struct VehicleAudit {
  int rays_through = 0;   // beams whose ray from the sensor to its return crosses the core
  int points_inside = 0;  // returns inside the core
  // Rays crossing each flank (audit_flank) over at least structure.map_flank_min_ray_m.
  std::array<int, 4> flank_rays{};
  // Flanks crossed by at least structure.map_flank_min_rays of them and map_flank_min_fraction
  // of the most crossed flank's count.
  int free_flanks = 0;
  bool keep = true;  // within every limit (or the check is off)
};

// The core of `box` (world frame): its sides scaled by structure.map_core_length_ratio and
// map_core_width_ratio, so that a vehicle shorter or narrower than the model's box, or one off
// by a registration error, still blocks every ray that crosses its core.
OrientedBox audit_core(const OrientedBox& box, const StructureOptions& structure);

// A flank of `box` (world frame): the rectangle structure.map_flank_gap_m outside the box side
// `flank` faces and map_flank_depth_m deep, as long as that side less the gap at each end (at
// least 0.1 m), so that the rays past the box's corners, and a wall's face a little inside a
// box fitted to it, fall outside every flank. A vehicle stands free, so rays cross most of its
// flanks (the aisle before it, the gaps beside it, the lane behind it); a box behind a wall, or
// inside a building's corner, has rays on the flanks facing the robot only.
OrientedBox audit_flank(const OrientedBox& box, Flank flank, const StructureOptions& structure);

// Audits each of `vehicles` against `scans`: rays and returns within
// structure.map_audit_range_m of the scan's sensor, from scans within map_audit_window_s of the
// time the vehicle was observed (a car that arrives or leaves later on a long run is no
// structure; < 0: the whole run). A vehicle is dropped (keep = false) with more
// than map_max_rays_through crossing rays or more than map_max_points_inside returns in its core
// (a limit < 0 turns that test off), or with some but fewer than map_min_free_flanks free flanks
// (0 turns it off; none free is no evidence either way). Cost O(scans x points x boxes near the
// scan). Pure.
std::vector<VehicleAudit> audit_vehicles(const std::vector<AuditedVehicle>& vehicles,
                                         const std::vector<AuditScan>& scans,
                                         const StructureOptions& structure);

}  // namespace parkmap
