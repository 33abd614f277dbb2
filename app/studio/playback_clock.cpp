#include "app/studio/playback_clock.h"

#include <limits>

namespace parkmap::studio {

void PlaybackClock::set_speed(double speed, double wall_s) {
  // Re-anchor at the current log time so changing speed never jumps.
  const double now_scan = as_fast_as_possible() ? anchor_scan_s_ : scan_time_at(wall_s);
  speed_ = speed > 0.0 ? speed : 0.0;
  anchor(now_scan, wall_s);
}

void PlaybackClock::anchor(double scan_t_s, double wall_s) {
  anchor_scan_s_ = scan_t_s;
  anchor_wall_s_ = wall_s;
}

double PlaybackClock::scan_time_at(double wall_s) const {
  if (as_fast_as_possible()) return std::numeric_limits<double>::infinity();
  return anchor_scan_s_ + speed_ * (wall_s - anchor_wall_s_);
}

}  // namespace parkmap::studio
