#pragma once
// Wheel odometry with realistic drift (SimOptions, "Odometry"): systematic distance and turn
// scale errors, a heading bias per metre, and random errors growing with the square root of
// the distance and of the angle turned, integrated into a dead-reckoned pose. Not thread-safe.
#include "core/geometry/pose2.h"
#include "core/sim/sim_options.h"
#include "core/sim/sim_random.h"

namespace parkmap {

class OdometryModel {
 public:
  // The dead-reckoned pose starts at `start` (the world origin for the simulator).
  OdometryModel(const SimOptions& options, SimRandom rng, const Pose2& start = Pose2{});

  // Advances by the true motion from `true_prev` to `true_now` (any common frame) and
  // returns the new dead-reckoned pose.
  const Pose2& step(const Pose2& true_prev, const Pose2& true_now);
  // The noisy increment for a true robot-frame increment `delta` (the equations in
  // SimOptions); step() composes these.
  Pose2 noisy_delta(const Pose2& delta);

  const Pose2& pose() const { return pose_; }

 private:
  SimOptions o_;
  SimRandom rng_;
  Pose2 pose_;
};

}  // namespace parkmap
