#pragma once
// PlaybackClock: maps wall-clock time to log time for playback at a speed (0.25x..16x) or "as
// fast as possible". Pure arithmetic: the worker feeds it wall times, tests feed it numbers.
namespace parkmap::studio {

class PlaybackClock {
 public:
  // Speed as a multiple of real time; 0 means as fast as possible.
  void set_speed(double speed, double wall_s);
  double speed() const { return speed_; }
  bool as_fast_as_possible() const { return speed_ <= 0.0; }

  // Log time `scan_t_s` is shown at wall time `wall_s` (on play, seek or speed change).
  void anchor(double scan_t_s, double wall_s);
  // The log time due at `wall_s`; for "as fast as possible", +infinity.
  double scan_time_at(double wall_s) const;

 private:
  double speed_ = 1.0;
  double anchor_scan_s_ = 0.0;
  double anchor_wall_s_ = 0.0;
};

}  // namespace parkmap::studio
