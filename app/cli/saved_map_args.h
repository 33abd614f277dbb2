#pragma once
// `parkmap run ... --map PREV/map.json [--initial-pose X,Y,THETA|unknown]` (issue 20): a later
// visit localised in a saved map. The map's structure is what its run saw: PREV/structure.csv
// beside map.json (parkmap run writes it), else the occupied cells of PREV/grid.yaml.
#include <memory>
#include <optional>
#include <string>

#include "app/cli/args.h"
#include "core/revisit/saved_map_structure.h"
#include "core/scanmatch/scan_match_options.h"

namespace parkmap::cli {

// "X,Y,THETA": metres, metres, radians, the new run's first robot pose in the saved map's
// frame. Throws UsageError naming --initial-pose.
Pose2 parse_initial_pose(const std::string& text);

// The saved map of --map (nullptr without it). Throws InputError naming the file when map.json
// is not a parkmap map, when its grid is missing or malformed, or holds no structure; UsageError
// for --initial-pose without --map.
std::shared_ptr<const SavedMapStructure> saved_map_from_args(const Args& args,
                                                             const ScanMatchOptions& options);

}  // namespace parkmap::cli
