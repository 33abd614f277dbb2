#pragma once
// Duplicates after the refinement (issue 19, beyond the paper): the map builder keeps one of two
// conflicting landmarks where the filter placed them on top of each other (4, conflict_overlap),
// but a car seen on a first pass and again after a loop the filter had not closed became two
// landmarks metres apart; once the refinement has closed the loop they lie on one place. The
// one seen more often stays and takes the other's observations.
#include <vector>

#include "core/mapping/vehicle_map.h"

namespace parkmap {

// Merges vehicles whose boxes overlap by more than `min_overlap` (f of eq. 2; < 0 merges
// nothing): the one with more observations (the earlier on a tie) stays, with both's
// observation counts, the earlier first and the later last sighting and the better support.
// Returns, for every vehicle of `vehicles` (in order), the index of the vehicle of the result it
// went into. Pure.
std::vector<int> merge_duplicate_vehicles(std::vector<MapVehicle>& vehicles, double min_overlap);

}  // namespace parkmap
