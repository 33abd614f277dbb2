#pragma once
// A SICK LMS 2xx seen as a measurement model: beam geometry and timing (a mirror turning at
// 75 Hz, interlaced revolutions for 0.5 and 0.25 deg), then per beam the nearest surface, range
// noise and quantisation, dark-paint dropouts, random dropouts and mixed pixels at depth edges.
// Immutable after construction; scan() is thread-safe given its own SimRandom.
#include <vector>

#include "core/geometry/pose2.h"
#include "core/scan/laser_scan.h"
#include "core/sim/ray_caster.h"
#include "core/sim/sim_options.h"
#include "core/sim/sim_random.h"

namespace parkmap {

class LmsScanner {
 public:
  // Throws InputError naming the option when the resolution / field of view is not one the
  // LMS 2xx offers (0.25 deg needs a field of view of at most 100 deg) or a value is invalid.
  explicit LmsScanner(const SimOptions& options);

  int beams() const { return beams_; }
  double angle_min_rad() const { return angle_min_; }
  double angle_increment_rad() const { return increment_; }
  int revolutions_per_scan() const { return revolutions_; }
  double scan_period_s() const { return revolutions_ / options_.mirror_rate_hz; }
  // Time from the start of the scan at which beam i is measured.
  double beam_offset_s(int i) const { return offsets_[static_cast<size_t>(i)]; }
  // Mean of the beam times: the scan's timestamp and truth pose refer to start + this.
  double mean_offset_s() const { return mean_offset_; }
  Pose2 sensor_in_robot() const {
    return {options_.sensor_x_m, options_.sensor_y_m, options_.sensor_theta_rad};
  }

  // One scan. Beam i is cast from the sensor pose at its own time, interpolated linearly
  // between `sensor_at_start` and `sensor_at_end` (poses at the scan's start and end; pass
  // the same pose twice for a scan without motion). `t_s` becomes the scan's timestamp.
  LaserScan scan(const RayCaster& world, const Pose2& sensor_at_start, const Pose2& sensor_at_end,
                 double t_s, const std::vector<uint8_t>* kerb_visible, SimRandom& rng) const;

 private:
  SimOptions options_;
  int beams_ = 0;
  int revolutions_ = 1;
  double angle_min_ = 0.0, increment_ = 0.0, mean_offset_ = 0.0;
  std::vector<double> offsets_;
};

}  // namespace parkmap
