#include "core/mapping/duplicate_vehicles.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/mapping/similarity.h"

namespace parkmap {

std::vector<int> merge_duplicate_vehicles(std::vector<MapVehicle>& vehicles, double min_overlap) {
  const size_t n = vehicles.size();
  std::vector<int> into(n);
  std::iota(into.begin(), into.end(), 0);
  if (min_overlap < 0.0 || n < 2) return into;
  // Most observed first, so that every duplicate goes into the best observed of its place.
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return vehicles[a].observations > vehicles[b].observations;
  });
  std::vector<int> keeper(n, -1);  // the vehicle each one merges into (itself if it stays)
  std::vector<size_t> kept;
  for (size_t i : order) {
    const OrientedBox box = vehicles[i].box();
    const double diag = std::hypot(box.length_m, box.width_m);
    for (size_t k : kept) {
      const OrientedBox other = vehicles[k].box();
      if (!may_overlap(box, diag, other, std::hypot(other.length_m, other.width_m))) continue;
      if (overlap_similarity(box, other) > min_overlap) {
        keeper[i] = static_cast<int>(k);
        break;
      }
    }
    if (keeper[i] < 0) {
      keeper[i] = static_cast<int>(i);
      kept.push_back(i);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (keeper[i] == static_cast<int>(i)) continue;
    MapVehicle& k = vehicles[static_cast<size_t>(keeper[i])];
    const MapVehicle& d = vehicles[i];
    k.observations += d.observations;
    k.first_seen_s = std::min(k.first_seen_s, d.first_seen_s);
    k.last_seen_s = std::max(k.last_seen_s, d.last_seen_s);
    k.support = std::max(k.support, d.support);
  }
  // Compact in the original order; the map's ids stay the kept vehicles' own.
  std::vector<int> position(n, -1);
  std::vector<MapVehicle> out;
  for (size_t i = 0; i < n; ++i) {
    if (keeper[i] != static_cast<int>(i)) continue;
    position[i] = static_cast<int>(out.size());
    out.push_back(vehicles[i]);
  }
  for (size_t i = 0; i < n; ++i) into[i] = position[static_cast<size_t>(keeper[i])];
  vehicles = std::move(out);
  return into;
}

}  // namespace parkmap
