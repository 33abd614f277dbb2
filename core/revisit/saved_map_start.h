#pragma once
// Where a later visit's run sits in a saved map (issue 20): the rigid transform from the run's
// own frame (its first pose at the origin) to the saved map's, from the given start or, when
// the start is unknown, by global relocalisation; then the steps tracked through the saved
// structure for the refinement's priors.
#include <optional>
#include <vector>

#include "core/mapping/refinement_step.h"
#include "core/pipeline/params.h"
#include "core/revisit/map_localisation.h"
#include "core/revisit/map_relocalisation.h"
#include "core/revisit/saved_map_structure.h"

namespace parkmap {

struct SavedMapStart {
  std::optional<Pose2> transform;  // run frame -> saved map frame; nullopt: start not found
  bool relocalised = false;        // found by relocalisation (the start was unknown)
  Relocalisation relocalisation;   // its report, when it ran
  MapLocalisation localisation;    // the steps tracked from there (priors in the saved frame)
};

// `run_poses`: the steps' poses in the run's frame (one per step). Pure function.
SavedMapStart start_in_saved_map(const RefinementSteps& steps, const std::vector<Pose2>& run_poses,
                                 const SavedMapStructure& saved, const Params& params);

}  // namespace parkmap
