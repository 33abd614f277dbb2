#pragma once
// The drive of the simulated robot along a DrivePath: the waypoint polyline with corners
// rounded by circular arcs (so heading and odometry are smooth), and a speed profile from the
// waypoints' speeds, limited in arcs by the lateral acceleration and smoothed by a longitudinal
// acceleration limit. Immutable after construction; thread-safe to read.
#include <vector>

#include "core/geometry/pose2.h"
#include "core/sim/layout.h"

namespace parkmap {

class Drive {
 public:
  static constexpr double kMaxLongitudinalAccel_mps2 = 1.0;

  // Throws InputError ("path.waypoints[3]: ...") for coincident waypoints or U-turns sharper
  // than 170 deg.
  explicit Drive(const DrivePath& path);

  double length_m() const { return length_m_; }
  bool loop() const { return loop_; }
  // Time to drive one lap (or the open path once), seconds.
  double lap_duration_s() const { return lap_s_; }

  // Pose on the path (frame of the layout) at arc length s: wrapped for a loop, clamped to
  // the ends for an open path.
  Pose2 pose_at_distance(double s_m) const;
  // Arc length travelled after t seconds from the start: a loop repeats, an open path stops
  // at its end (the robot then stands still).
  double distance_at_time(double t_s) const;
  Pose2 pose_at_time(double t_s) const { return pose_at_distance(distance_at_time(t_s)); }
  // Planned speed at arc length s (m/s).
  double speed_at_distance(double s_m) const;

 private:
  struct Piece {  // a line (radius 0) or an arc
    Eigen::Vector2d start;
    double heading = 0.0;  // tangent direction at the start
    double length = 0.0;
    double curvature = 0.0;  // signed, 1/m (0 for lines)
    double s0 = 0.0;         // arc length at the start
  };
  void add_line(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void add_arc(const Eigen::Vector2d& a, double heading, double length, double curvature);
  double wrap(double s_m) const;

  std::vector<Piece> pieces_;
  double length_m_ = 0.0;
  bool loop_ = false;
  double lap_s_ = 0.0;
  double grid_m_ = 0.05;   // spacing of the speed/time tables
  std::vector<double> v_;  // speed at s = i * grid_m_
  std::vector<double> t_;  // time to reach s = i * grid_m_
};

}  // namespace parkmap
