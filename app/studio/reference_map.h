#pragma once
// File > Open reference map (issue 20 item 4): an earlier visit's map (map A: map.json with the
// grid.yaml `parkmap run` writes beside it) compared with the studio's current map (map B):
// what changed (core/revisit/map_diff.h, as `parkmap diff A B`) and the bays with their state
// for B (core/revisit/bays.h over A and B, as `parkmap bays A B`). A's structure (structure.csv
// or its grid, as `parkmap run --map` reads it) is what the studio's pipeline tracks the
// current run in (PipelineRunner::set_saved_map). No Qt: the comparison runs on a worker thread
// and hands the UI an immutable ReferenceComparison.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/grid/grid_map.h"
#include "core/mapping/vehicle_map.h"
#include "core/revisit/bays.h"
#include "core/revisit/map_diff.h"

namespace parkmap::studio {

// One comparison of the reference map with one current map. Immutable once made.
struct ReferenceComparison {
  // The diff; null when diff_maps refused (diff_error says why: B has no vehicle yet, or the
  // maps show no common car park and frame).
  std::shared_ptr<const MapDiff> diff;
  std::string diff_error;
  // The bays of A and B, state for B; null when infer_bays refused (bays_error says why).
  std::shared_ptr<const BayLayout> bays;
  std::string bays_error;
  bool grid_b = false;  // B had a grid (without one, A's unmatched vehicles are unobserved)
  // The latest run->reference transform of the live tracking B's vehicles were moved by before
  // the comparison (each by the transform of its own time, ReferenceSession::submit); nullopt:
  // B was compared as given (already in A's frame: the refined map of a localised run, or no
  // tracking).
  std::optional<Pose2> moved_by;
  std::array<int, kChangeKinds> changes{};  // by Change, zero without a diff
  int bays_occupied = 0, bays_free = 0, bays_unknown = 0;
  // The map compared (identity only, never dereferenced; set by ReferenceSession): which of
  // the frames' maps this result is for.
  const void* map_b = nullptr;
  int count(Change c) const { return changes[static_cast<size_t>(c)]; }
};

class ReferenceMap {
 public:
  // `grid` null: A has no grid (B's unmatched vehicles are then all unobserved). `what` names
  // A in errors (its path). `structure`: what A's run saw (world frame), for tracking a second
  // visit in A; null: none (no live localisation).
  ReferenceMap(VehicleMap map, std::optional<GridMap> grid, std::string what,
               std::shared_ptr<const std::vector<Eigen::Vector2d>> structure = nullptr,
               std::string structure_from = "");
  // Loads map.json at `map_path`, the grid.yaml beside it when there is one and the structure
  // `parkmap run --map` localises against (core/io/saved_structure_files.h: structure.csv, else
  // the grid's occupied cells). Throws InputError naming the file on bad input.
  static ReferenceMap load(const std::string& map_path);

  const VehicleMap& map() const { return map_; }
  const GridMap* grid() const { return grid_ ? &*grid_ : nullptr; }
  const std::string& what() const { return what_; }
  // A's structure (null: none beside map.json) and the file it came from.
  const std::shared_ptr<const std::vector<Eigen::Vector2d>>& structure() const {
    return structure_;
  }
  const std::string& structure_from() const { return structure_from_; }

  // Compares with the current map `b` (world frame shared with A: the second visit run from
  // A's start, or moved into A's frame by the caller) and its grid `grid_b` (null before the log's
  // last scan: then every vehicle of A without a match is unobserved, as in `parkmap diff` without
  // B's grid). Never throws on the maps' content: refusals land in diff_error / bays_error.
  // Thread-safe (const).
  ReferenceComparison compare(const VehicleMap& b, const GridMap* grid_b,
                              const std::string& what_b = "current map") const;

 private:
  VehicleMap map_;
  std::optional<GridMap> grid_;
  std::string what_;
  std::shared_ptr<const std::vector<Eigen::Vector2d>> structure_;
  std::string structure_from_;
};

}  // namespace parkmap::studio
