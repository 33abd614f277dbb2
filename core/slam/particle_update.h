#pragma once
// The per-particle measurement step of FastSLAM (Montemerlo et al., cited in section 4), for
// any landmark kind of landmark_model.h:
//   1. for each observation in turn, maximum-likelihood association among the gated landmarks
//      near it, with S = H P H^T + R + G Sigma G^T (landmark, sensor and pose uncertainty);
//      the predictive likelihood multiplies into the weight (log domain), an unexplained
//      observation contributes p0;
//   2. FastSLAM 2.0 proposal: every associated observation sharpens the pose gaussian
//      (Kalman form: mu += K nu, Sigma = (I - K G) Sigma) before the particle samples its pose
//      from it; a prior with zero covariance (a pose already sampled from the motion model)
//      gives exactly FastSLAM 1.0;
//   3. EKF updates of the associated landmarks from the sampled pose; new landmarks for the
//      observations farther than new_landmark_gate from every landmark.
#include <vector>

#include "core/landmark/observation.h"
#include "core/slam/motion_model.h"
#include "core/slam/particle.h"
#include "core/slam/slam_options.h"

namespace parkmap {

// What every particle of one scan step shares.
struct ScanStep {
  const SlamOptions* options = nullptr;
  Pose2 mount;  // scan.sensor_in_robot
  double t_s = 0.0;
  std::vector<int>* birth_ids = nullptr;  // per observation: id of the landmark it started
  int* next_id = nullptr;                 // next unused landmark id
  Rng* rng = nullptr;
};

struct UpdateCounts {
  int associated = 0;
  int created = 0;
};

// Updates `p` (pose, weight, landmarks) with `observations` (sensor frame). `association`
// receives per observation the id of the landmark it updated or started, -1 for none.
template <class Model>
void update_particle(Particle& p, const MotionPrior& prior,
                     const std::vector<LandmarkObservation>& observations, const ScanStep& step,
                     std::vector<int>& association, UpdateCounts& counts);

}  // namespace parkmap
