#include "core/revisit/bays.h"

#include <algorithm>
#include <cmath>

#include "core/io/diagnostic.h"
#include "core/revisit/bay_rows.h"
#include "core/revisit/grid_coverage.h"

namespace parkmap {
namespace {

struct Place {
  Pose2 pose;
  int last_id = -1;  // the last map's vehicle at this place
  int seen = 0;      // how many vehicles (of all maps) merged into it
};

// One place per spot over all maps, in map order: each vehicle joins the nearest place within
// the same-place tolerances that no vehicle of its own map took yet.
std::vector<Place> places_of(const std::vector<VehicleMap>& maps, const BayOptions& o) {
  std::vector<Place> places;
  for (size_t m = 0; m < maps.size(); ++m) {
    const size_t before = places.size();
    std::vector<char> taken(before, 0);
    for (const auto& v : maps[m].vehicles) {
      int best = -1;
      double best_d = o.same_place_m;
      for (size_t p = 0; p < before; ++p) {
        const double d = (places[p].pose.translation() - v.pose.translation()).norm();
        if (!taken[p] && d <= best_d &&
            std::abs(normalize_axis(places[p].pose.theta - v.pose.theta)) <=
                o.same_place_angle_rad) {
          best = static_cast<int>(p);
          best_d = d;
        }
      }
      const bool last = m + 1 == maps.size();
      if (best < 0) {
        places.push_back({v.pose, last ? v.id : -1, 1});
        continue;
      }
      taken[static_cast<size_t>(best)] = 1;
      Place& p = places[static_cast<size_t>(best)];
      if (last) {
        p.pose = v.pose;  // the current visit's pose
        p.last_id = v.id;
      }
      ++p.seen;
    }
  }
  return places;
}

// The vehicle model's size in the maps (the first vehicle's; maps carry one model).
OrientedBox bay_box(const BayRowFit& r, int k, const MapVehicle& model) {
  OrientedBox box{Pose2(0, 0, r.axis_rad), model.length_m, model.width_m};
  const Eigen::Vector2d c = r.bay_centre(k);
  box.pose = Pose2(c.x(), c.y(), r.axis_rad);
  if (r.parallel) {
    box.length_m = r.pitch_m;
  } else {
    const double s =
        std::abs(std::cos(r.axis_rad) * r.direction.y() - std::sin(r.axis_rad) * r.direction.x());
    box.width_m = r.pitch_m * s;
  }
  return box;
}

// Whether gap bay k of row r lies in a gap the pitch fills with whole bays (BayOptions).
bool in_whole_gap(const BayRowFit& r, const std::vector<Pose2>& poses, int k, const BayOptions& o) {
  size_t next = 0;
  while (next < r.bay_of.size() && r.bay_of[next] < k) ++next;
  if (next == 0 || next == r.bay_of.size()) return false;  // beyond the row's ends
  const int ka = r.bay_of[next - 1], kb = r.bay_of[next];
  if (kb - ka - 1 > o.max_gap_bays) return false;
  const Eigen::Vector2d a = poses[static_cast<size_t>(r.members[next - 1])].translation();
  const Eigen::Vector2d b = poses[static_cast<size_t>(r.members[next])].translation();
  const double gap = r.direction.dot(b - a);
  return std::abs(gap - (kb - ka) * r.pitch_m) <= o.gap_tolerance * r.pitch_m;
}

// Whether bay k of row r lies between two bays the last map has a vehicle in: its sensor then
// passed both neighbours, the best a map without a grid can say of a bay being seen.
bool between_last(const BayRowFit& r, const std::vector<Place>& places, int k) {
  bool before = false, after = false;
  for (size_t m = 0; m < r.members.size(); ++m) {
    if (places[static_cast<size_t>(r.members[m])].last_id < 0) continue;
    before = before || r.bay_of[m] < k;
    after = after || r.bay_of[m] > k;
  }
  return before && after;
}

}  // namespace

BayLayout infer_bays(const std::vector<VehicleMap>& maps, const std::vector<const GridMap*>& grids,
                     const BayOptions& o, const std::vector<std::string>& whats) {
  auto what = [&](size_t i) {
    return i < whats.size() ? whats[i] : "map " + std::to_string(i + 1);
  };
  const std::string what_last = what(maps.empty() ? 0 : maps.size() - 1);
  const MapVehicle* model = nullptr;
  for (const auto& m : maps) {
    if (!m.vehicles.empty() && !model) model = &m.vehicles.front();
  }
  if (!model) throw InputError(what_last + ": no vehicles in any map (nothing to infer bays from)");
  const std::vector<Place> places = places_of(maps, o);
  std::vector<Pose2> poses;
  for (const auto& p : places) poses.push_back(p.pose);
  const VehicleMap& last = maps.back();
  const GridMap* last_grid = grids.size() >= maps.size() ? grids[maps.size() - 1] : nullptr;
  std::vector<OrientedBox> boxes;  // every map's vehicle places, left out of the checks
  for (const auto& m : maps) {
    for (const auto& v : m.vehicles) boxes.push_back(v.box());
  }
  const std::vector<OrientedBox> vehicle_boxes = vehicle_places(boxes, o.structure);
  for (size_t i = 0; last_grid && i + 1 < maps.size() && i < grids.size(); ++i) {
    if (!grids[i]) continue;
    StructureAgreement there, back;
    check_same_structure(*grids[i], *last_grid, o.structure, vehicle_boxes, vehicle_boxes, what(i),
                         what_last, there, back);
  }

  BayLayout out;
  for (const BayRowFit& r : fit_rows(poses, o)) {
    if (r.pitch_m <= 0.0) {
      ++out.lone;
      continue;
    }
    const int row_index = static_cast<int>(out.rows.size());
    BayRow row;
    row.pitch_m = r.pitch_m;
    row.axis_rad = r.axis_rad;
    for (int k = 0; k < r.bays(); ++k) {
      Bay bay;
      bay.box = bay_box(r, k, *model);
      bay.row = row_index;
      bay.index = k;
      bool used = false;
      for (size_t m = 0; m < r.members.size(); ++m) {
        if (r.bay_of[m] != k) continue;
        used = true;
        const Place& p = places[static_cast<size_t>(r.members[m])];
        if (p.last_id >= 0) bay.vehicle_id = p.last_id;
      }
      if (!used && !in_whole_gap(r, poses, k, o)) continue;
      if (bay.vehicle_id < 0) {
        // A vehicle of the last map standing in the bay off the row's line or axis.
        for (const auto& v : last.vehicles) {
          if (bay.box.contains(v.pose.translation())) bay.vehicle_id = v.id;
        }
      }
      const bool seen_free =
          last_grid ? footprint_view(*last_grid, bay.box, o.footprint_shrink_m).free_fraction() >=
                          o.clear_view_fraction
                    : between_last(r, places, k);
      if (bay.vehicle_id >= 0) {
        bay.state = BayState::kOccupied;
      } else if (seen_free) {
        bay.state = BayState::kFree;
      } else if (used) {
        bay.state = BayState::kUnknown;
      } else {
        ++out.unseen;
        continue;
      }
      (bay.state == BayState::kOccupied ? row.occupied
       : bay.state == BayState::kFree   ? row.free
                                        : row.unknown)++;
      out.bays.push_back(bay);
    }
    out.rows.push_back(row);
  }
  return out;
}

}  // namespace parkmap
