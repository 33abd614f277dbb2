#pragma once
// Localisation of a run's update steps in a saved map's structure (issue 20): the absolute pose
// priors that put the new visit's path, and so its map, in the saved map's frame without the
// drift of exploring. Beyond the paper (which maps each visit afresh).
#include <vector>

#include "core/geometry/pose2.h"
#include "core/mapping/pose_prior.h"
#include "core/mapping/refinement_step.h"
#include "core/revisit/map_localisation_options.h"
#include "core/revisit/saved_map_structure.h"
#include "core/scanmatch/scan_match_options.h"
#include "core/slam/slam_options.h"

namespace parkmap {

struct MapLocalisation {
  std::vector<PosePrior> priors;  // one per step whose match was used
  int steps = 0;                  // steps tried (those with their scan's points kept)
  int gated = 0;                  // accepted matches refused by the gate (an aliased fix)
  double mean_score = 0.0;        // of the matches used
};

// Tracks the steps through `saved.structure` by an extended Kalman filter: the prediction is
// the previous step's estimate moved by `path`'s relative motion between the two (the motion
// factors' dead reckoning) with the odometry model's noise of that motion (slam.odom_noise_*);
// step 0 starts from path[0] with revisit.initial_sigma_*. Each step's scan is matched from the
// prediction (ScanMatcher: score and degeneracy tests); an accepted match within
// revisit.gate_chi2 of the prediction updates it and becomes a prior with the match's
// covariance (match_motion_covariance). `path` in the saved map's frame, one pose per step.
// Pure function.
MapLocalisation localise_steps(const RefinementSteps& steps, const std::vector<Pose2>& path,
                               const SavedMapStructure& saved, const ScanMatchOptions& options,
                               const SlamOptions& slam, const MapLocalisationOptions& revisit);

}  // namespace parkmap
