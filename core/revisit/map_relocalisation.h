#pragma once
// Global relocalisation in a saved map (issue 20, `--initial-pose unknown`): where in the saved
// structure the run started, found by a branch-and-bound correlative search (Olson 2009; Hess
// et al. 2016 sec. V) over the whole map and every heading, with the rows' aliasing guarded as
// the loop closures' is (the best pose at least min_separation_m from the match must score
// clearly less), so an ambiguous start is refused rather than guessed.
#include <string>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/mapping/refinement_step.h"
#include "core/revisit/map_localisation_options.h"
#include "core/revisit/saved_map_structure.h"
#include "core/scanmatch/scan_match_options.h"

namespace parkmap {

struct Relocalisation {
  bool found = false;
  Pose2 pose;                      // the first step's robot pose in the saved map's frame (found)
  double score = 0.0;              // refined match score
  double alternative_score = 0.0;  // the best pose min_separation_m or more away
  Pose2 alternative;
  std::string refused;  // why not found: "too few points", "low score", "ambiguous"
};

// `path`: the run's own path (e.g. motion_only_path in the run's frame), one pose per step.
// Pure function; seconds for a car park (the search covers the whole grid).
Relocalisation relocalise(const RefinementSteps& steps, const std::vector<Pose2>& path,
                          const SavedMapStructure& saved, const ScanMatchOptions& options,
                          const MapLocalisationOptions& revisit);

}  // namespace parkmap
