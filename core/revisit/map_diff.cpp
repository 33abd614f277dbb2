#include "core/revisit/map_diff.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "core/io/diagnostic.h"

namespace parkmap {
namespace {

struct Pair {
  size_t a, b;
  double cost;
};

// Whether the two grids disagree around p (StructureCheckOptions local test, both ways).
bool drifted_near(const GridMap& own, const GridMap& other, const Eigen::Vector2d& p,
                  const StructureCheckOptions& o, const std::vector<OrientedBox>& own_places,
                  const std::vector<OrientedBox>& other_places) {
  for (const auto& s :
       {structure_agreement_near(own, other, o.tolerance_m, p, o.local_radius_m, own_places),
        structure_agreement_near(other, own, o.tolerance_m, p, o.local_radius_m, other_places)}) {
    if (s.compared >= o.local_min_cells && s.disagreement() > o.max_disagreement) return true;
  }
  return false;
}

// An unmatched vehicle: left / arrived when the other visit saw its place clearly and the two
// grids agree around it.
MapChange unmatched(const MapVehicle& v, const GridMap* own, const GridMap* other, Change seen_as,
                    const MapDiffOptions& o, const std::vector<OrientedBox>& own_places,
                    const std::vector<OrientedBox>& other_places) {
  MapChange c;
  c.pose = v.pose;
  c.length_m = v.length_m;
  c.width_m = v.width_m;
  const double free =
      other ? footprint_view(*other, v.box(), o.footprint_shrink_m).free_fraction() : 0.0;
  if (other && free >= o.clear_view_fraction &&
      !(own &&
        drifted_near(*own, *other, v.pose.translation(), o.structure, own_places, other_places))) {
    c.change = seen_as;
    c.confidence = free * std::clamp(v.support, 0.0, 1.0);
  } else {
    c.change = Change::kUnobserved;
    c.confidence = free;
  }
  return c;
}

// Some positive evidence that A and B show one car park in one frame before anything is called
// left or arrived: static structure compared in common (check_same_structure refused it if it
// disagreed), or vehicles found unchanged. Two maps of different car parks with little
// structure seen (short drives, open lots) would otherwise match nothing and call every
// vehicle left where the other's floor happens to be free.
void require_common_ground(const MapDiff& diff, const VehicleMap& a, const VehicleMap& b,
                           const MapDiffOptions& o, const std::string& what_a,
                           const std::string& what_b) {
  if (!diff.grid_a && !diff.grid_b) return;  // no left or arrived possible
  const int cells = std::max(diff.a_in_b.compared, diff.b_in_a.compared);
  if (cells >= o.structure.min_cells) return;
  const double smaller = static_cast<double>(std::min(a.vehicles.size(), b.vehicles.size()));
  const double need =
      std::max(std::min<double>(o.min_unchanged, 0.5 * smaller), o.min_unchanged_share * smaller);
  const int unchanged = diff.count(Change::kUnchanged);
  if (unchanged >= need) return;
  std::ostringstream msg;
  msg << what_a << " and " << what_b
      << ": nothing shows they are one car park in one frame: " << unchanged
      << " vehicles unchanged (at least " << need << " needed) and " << cells
      << " cells of static structure compared (at least " << o.structure.min_cells << " needed)";
  throw InputError(msg.str());
}

// The offset of matched pair i (B's centre minus A's) less the drift between the two maps
// around it: the median offset of the other matched pairs within drift_radius_m (when at least
// two), so that a car counts as moved against its neighbours, not against a map that drifted.
Eigen::Vector2d drift_free_offset(size_t i, const VehicleMap& a, const VehicleMap& b,
                                  const std::vector<int>& match_a, const MapDiffOptions& o) {
  auto offset = [&](size_t k) {
    return Eigen::Vector2d(b.vehicles[static_cast<size_t>(match_a[k])].pose.translation() -
                           a.vehicles[k].pose.translation());
  };
  const Eigen::Vector2d own = offset(i);
  if (!(o.drift_radius_m > 0.0)) return own;
  std::vector<double> dx, dy;
  for (size_t k = 0; k < a.vehicles.size(); ++k) {
    if (k == i || match_a[k] < 0) continue;
    if ((a.vehicles[k].pose.translation() - a.vehicles[i].pose.translation()).norm() >
        o.drift_radius_m) {
      continue;
    }
    dx.push_back(offset(k).x());
    dy.push_back(offset(k).y());
  }
  if (dx.size() < 2) return own;
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  return own - Eigen::Vector2d(median(dx), median(dy));
}

}  // namespace

const char* change_name(Change c) {
  switch (c) {
    case Change::kUnchanged:
      return "unchanged";
    case Change::kMoved:
      return "moved";
    case Change::kLeft:
      return "left";
    case Change::kArrived:
      return "arrived";
    case Change::kUnobserved:
      break;
  }
  return "unobserved";
}

int MapDiff::count(Change c) const {
  return static_cast<int>(std::count_if(changes.begin(), changes.end(),
                                        [c](const MapChange& m) { return m.change == c; }));
}

MapDiff diff_maps(const VehicleMap& a, const GridMap* grid_a, const VehicleMap& b,
                  const GridMap* grid_b, const MapDiffOptions& o, const std::string& what_a,
                  const std::string& what_b) {
  for (const auto* m : {&a, &b}) {
    if (m->vehicles.empty()) {
      throw InputError((m == &a ? what_a : what_b) +
                       (m->trees.empty() ? ": no vehicles (an empty map: nothing to compare)"
                                         : ": a tree map (diff compares vehicle maps)"));
    }
  }
  MapDiff diff;
  diff.grid_a = grid_a != nullptr;
  diff.grid_b = grid_b != nullptr;
  // Both maps' vehicle places are left out of both directions: a car that left uncovers
  // structure (a kerb) one visit saw and the other did not, on either side.
  std::vector<OrientedBox> boxes;
  for (const auto* m : {&a, &b}) {
    for (const auto& v : m->vehicles) boxes.push_back(v.box());
  }
  const std::vector<OrientedBox> places = vehicle_places(boxes, o.structure);
  if (grid_a && grid_b) {
    check_same_structure(*grid_a, *grid_b, o.structure, places, places, what_a, what_b, diff.a_in_b,
                         diff.b_in_a);
  }

  // One-to-one matching, nearest first: the cost weighs the centre offset and the axis turn by
  // their unchanged tolerances, so a pair within both beats any pair outside either.
  std::vector<Pair> pairs;
  for (size_t i = 0; i < a.vehicles.size(); ++i) {
    for (size_t j = 0; j < b.vehicles.size(); ++j) {
      const MapVehicle &va = a.vehicles[i], &vb = b.vehicles[j];
      const double d = (va.pose.translation() - vb.pose.translation()).norm();
      const double turn = std::abs(normalize_axis(va.pose.theta - vb.pose.theta));
      if (d > o.same_bay_distance_m || turn > o.moved_angle_rad) continue;
      pairs.push_back({i, j, d / o.unchanged_distance_m + turn / o.unchanged_angle_rad});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
    return p.cost != q.cost ? p.cost < q.cost : std::tie(p.a, p.b) < std::tie(q.a, q.b);
  });
  std::vector<int> match_a(a.vehicles.size(), -1), match_b(b.vehicles.size(), -1);
  for (const Pair& p : pairs) {
    if (match_a[p.a] >= 0 || match_b[p.b] >= 0) continue;
    match_a[p.a] = static_cast<int>(p.b);
    match_b[p.b] = static_cast<int>(p.a);
  }

  for (size_t i = 0; i < a.vehicles.size(); ++i) {
    const MapVehicle& va = a.vehicles[i];
    if (match_a[i] < 0) {
      MapChange c = unmatched(va, grid_a, grid_b, Change::kLeft, o, places, places);
      c.id_a = va.id;
      diff.changes.push_back(c);
      continue;
    }
    const MapVehicle& vb = b.vehicles[static_cast<size_t>(match_a[i])];
    const double d = drift_free_offset(i, a, b, match_a, o).norm();
    const double turn = std::abs(normalize_axis(va.pose.theta - vb.pose.theta));
    MapChange c;
    c.change = d <= o.unchanged_distance_m && turn <= o.unchanged_angle_rad ? Change::kUnchanged
                                                                            : Change::kMoved;
    c.id_a = va.id;
    c.id_b = vb.id;
    c.pose = vb.pose;
    c.length_m = vb.length_m;
    c.width_m = vb.width_m;
    c.confidence = std::clamp(std::min(va.support, vb.support), 0.0, 1.0);
    diff.changes.push_back(c);
  }
  require_common_ground(diff, a, b, o, what_a, what_b);
  for (size_t j = 0; j < b.vehicles.size(); ++j) {
    if (match_b[j] >= 0) continue;
    MapChange c = unmatched(b.vehicles[j], grid_b, grid_a, Change::kArrived, o, places, places);
    c.id_b = b.vehicles[j].id;
    diff.changes.push_back(c);
  }
  return diff;
}

}  // namespace parkmap
