#pragma once
// A stage-2 vehicle hypothesis as a FastSLAM observation (paper section 2: the vehicle's pose
// relative to the robot) with a noise model that follows what the scan showed of the vehicle.
// The detector places the centre half a length behind the seen short side and half a width
// behind the seen long side, measuring the size where a side's far end is a true end
// (pose_refinement.h). So the centre's error along the axis depends on the view:
//   - short side seen and the length measured: small (obs_sigma_along_measured_m);
//   - short side seen, model length assumed: half the spread of true lengths
//     (obs_sigma_along_m; 3.8-5.2 m cars: 0.2 m);
//   - no short side seen: the centre slides along the seen long side (obs_sigma_along_unseen_m).
// Across the axis and in angle likewise with the long side. The observation also says which
// ends anchored the centre and the box size (core/slam/vehicle_size.h uses a landmark's own
// measured size to re-centre later model-size views). Section 4 of the paper needs the
// landmarks' uncertainty to be honest for the particles' weights to rank the hypotheses.
#include "core/detection/detection.h"
#include "core/detection/vehicle_model_options.h"
#include "core/landmark/observation.h"
#include "core/slam/slam_options.h"

namespace parkmap {

// What of a hypothesis' outline its kept pieces (filtered_pieces) show, box frame.
struct VisibleSides {
  double long_side_m = 0.0;      // total length of pieces within 20 deg of the axis
  double short_side_m = 0.0;     // ... within 20 deg of its normal
  bool length_measured = false;  // the refinement measured the length (box length != model)
  bool width_measured = false;
  // The box end (+1 / -1 along the axis of the normalised theta, 0: none) of the seen short
  // side, and the box side of the seen long side.
  int anchor_x = 0;
  int anchor_y = 0;
};

VisibleSides visible_sides(const VehicleHypothesis& h, const VehicleModelOptions& vehicle);

// What fixed the centre along the vehicle's axis in a view.
enum class AlongFix {
  kLengthMeasured,  // a short side seen and the length measured (obs_sigma_along_measured_m)
  kModelLength,     // a short side seen, the model length assumed (obs_sigma_along_m)
  kNoShortSide,     // no short side seen: the centre slides along the long side (..._unseen_m)
};

// The noise model's classification of a view: the axis std follows whether a long side was
// seen (>= 1.5 m of it: obs_sigma_theta_rad, else obs_sigma_theta_end_only_rad), the std along
// the axis what fixed the length (a short side counts from 0.5 m). The one place both
// vehicle_slam_observation() and the model's check against truth (observation_noise.h) take it.
struct ObservationView {
  bool long_side = false;
  bool short_side = false;
  AlongFix along = AlongFix::kNoShortSide;
};
ObservationView observation_view(const VisibleSides& seen);

// The observation of `h` (sensor frame) with its noise; `scale` multiplies every std (rescued
// hypotheses, 4.1). `source` is the hypothesis' index in its Detection.
LandmarkObservation vehicle_slam_observation(const VehicleHypothesis& h, int source, double scale,
                                             const SlamOptions& slam,
                                             const VehicleModelOptions& vehicle);

}  // namespace parkmap
