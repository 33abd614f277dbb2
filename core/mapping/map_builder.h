#pragma once
// Map construction from FastSLAM's particles (paper, section 4): "a single observation might be
// associated with different landmarks across the various SLAM hypotheses. The most likely group
// of hypotheses with the same data association for a given observation can be combined
// together to obtain the landmark to be represented in the final map while the rest of the
// hypotheses are ignored."
//
// A landmark id names a data association: every particle that started a landmark from the same
// observation shares its id (core/slam/particle_update.h). So
//   1. the group of an id is the set of particles holding it, its weight their total weight;
//   2. each group's estimates are combined: weighted mean (theta averaged modulo pi through
//      the doubled angle), covariance = weighted mean of (P + spread);
//   3. conflicting groups - different ids for one vehicle, i.e. boxes overlapping by more than
//      conflict_overlap (eq. 2) - keep only the most likely one; groups lighter than
//      min_group_weight or with fewer than min_observations are left out (observations of the
//      group's most likely particle, plus one per confirmations_per_observation of the id's
//      confirmations between update steps when given: confirmations.h).
#include <vector>

#include "core/detection/vehicle_model_options.h"
#include "core/mapping/confirmations.h"
#include "core/mapping/mapping_options.h"
#include "core/mapping/vehicle_map.h"
#include "core/mapping/vehicle_size_estimate.h"
#include "core/slam/fast_slam.h"

namespace parkmap {

struct MergedLandmark {
  int id = -1;
  int dim = 3;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // world frame; theta in (-pi/2, pi/2]
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  double weight = 0.0;    // total weight of its group
  int particles = 0;      // particles in its group
  int observations = 0;   // of the group's most likely particle
  double support = 0.0;   // best over the group
  double log_odds = 0.0;  // of the group's most likely particle
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;
  // The measured lengths and widths of the group's most likely particle's landmark.
  SizeSamples length, width;
};

// Steps 1-3. Particles with identical maps (shared versions) are visited once. Cost
// O(distinct maps * landmarks). Result sorted by id.
std::vector<MergedLandmark> merge_particle_hypotheses(const std::vector<Particle>& particles,
                                                      const LandmarkShape& shape,
                                                      const MappingOptions& options,
                                                      const Confirmations* confirmed = nullptr);

// Sets v's size, its std, what was measured and its class from `size`.
void set_size(MapVehicle& v, const VehicleSizeEstimate& size);

// The merged landmarks as map vehicles (ids kept) of their measured size (measured_size, with
// `van` for a van-wide vehicle of unmeasured length) or of the assumed one.
std::vector<MapVehicle> to_map_vehicles(const std::vector<MergedLandmark>& merged,
                                        const VehicleModelOptions& vehicle,
                                        bool measured_size = true, const VanPrior& van = {});

}  // namespace parkmap
