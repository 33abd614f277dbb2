#pragma once
// Which map vehicle a refinement observation lands on (beyond the paper: the final refinement's
// data association, core/mapping/refinement_problem.h, and the map rebuilt along the refined
// path, core/mapping/map_rebuild.h).
#include <vector>

#include "core/geometry/pose2.h"
#include "core/mapping/refinement_step.h"

namespace parkmap {

// The index in `vehicles` (world frame) of the vehicle that `ob`, seen from `sensor` (the
// step's sensor pose, world frame), lands on: the nearest in the Mahalanobis sense of ob.noise
// within gate_chi2, ob re-centred with the vehicle's length (`lengths`, one per vehicle, or
// shorter: then not re-centred; recentred(), refinement_step.h); vehicles farther than 3 m
// from where it puts the centre are not tried. -1 when none. Pure.
int nearest_vehicle(const Pose2& sensor, const RefinementObservation& ob,
                    const std::vector<Pose2>& vehicles, const std::vector<double>& lengths,
                    double gate_chi2);

}  // namespace parkmap
