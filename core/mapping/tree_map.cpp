#include "core/mapping/tree_map.h"

namespace parkmap {

std::vector<MapTree> to_map_trees(const std::vector<MergedLandmark>& merged) {
  std::vector<MapTree> out;
  out.reserve(merged.size());
  for (const MergedLandmark& m : merged) {
    MapTree t;
    t.id = m.id;
    t.position = m.mean.head<2>();
    t.diameter_m = m.support;
    t.cov = m.cov.topLeftCorner<2, 2>();
    t.observations = m.observations;
    t.first_seen_s = m.first_seen_s;
    t.last_seen_s = m.last_seen_s;
    out.push_back(t);
  }
  return out;
}

}  // namespace parkmap
