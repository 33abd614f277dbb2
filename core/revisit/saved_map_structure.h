#pragma once
// A saved map's structure as something to match scans against (issue 20): the surfaces its run
// saw (structure.csv beside its map.json, structure_points.h), each point a lone vertex in one
// submap's distance field. Walls, pillars, kerbs and the cars parked then are all in it; cars
// that left since are a minority of any scan's returns, which the matcher's robust refinement
// and score threshold absorb.
#include <memory>
#include <optional>

#include <vector>
#include "core/geometry/pose2.h"

#include <Eigen/Core>
#include "core/scanmatch/local_submap.h"
#include "core/scanmatch/scan_match_options.h"

namespace parkmap {

// What a run localised in a saved map starts from. Immutable once built; shared between threads.
struct SavedMapStructure {
  LocalSubmap structure;  // the grid's occupied cells, the saved map's (world) frame
  // The new run's first robot pose in that frame; nullopt: unknown (found by relocalisation).
  std::optional<Pose2> initial_pose;
  int points = 0;  // structure points
};

// Builds the structure from `points` (world frame) with the scan matcher's field options.
// Throws std::invalid_argument when there are none (nothing to localise against).
std::shared_ptr<const SavedMapStructure> saved_map_structure(
    const std::vector<Eigen::Vector2d>& points, const std::optional<Pose2>& initial_pose,
    const ScanMatchOptions& options);

}  // namespace parkmap
