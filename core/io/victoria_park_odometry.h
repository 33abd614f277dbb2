#pragma once
// Dead reckoning of the Victoria Park utility truck from its DRS.txt samples (speed of the left
// rear wheel encoder, steering angle of the front wheels), with the Ackermann model of the ACFR
// data set (Guivant & Nebot 2000; info.txt and car.bmp; the same equations as UFastSLAM's
// predictACFRu.m):
//
//   v_c       = v_e / (1 - tan(alpha) * H / L)   speed of the rear-axle centre
//   theta'    = v_c * tan(alpha) / L
//   (x, y)'   = v_c * (cos theta, sin theta)     rear-axle centre
//
// The robot frame is the centre of the rear axle, x forward, y left. The laser sits ahead of the
// front axle: sensor_in_robot = (L + a, b, 0) = (3.78 m, 0.5 m, 0). info.txt gives a = 0.95 m
// from the front axle; the published model uses a = 3.78 m from the rear axle, and the model's
// equations, x_laser' = v_c cos(theta) - theta' (a sin(theta) + b cos(theta)), place b to the
// left. Each sample's controls hold until the next sample (zero-order hold); over an interval
// the motion is integrated exactly (an arc of constant curvature). Not thread-safe.
#include "core/geometry/pose2.h"
#include "core/scan/odometry.h"

namespace parkmap {

struct DrsSample {
  double t_s = 0.0;
  double speed_mps = 0.0;     // encoder speed of the left rear wheel
  double steering_rad = 0.0;  // front wheel angle, positive to the left
};

struct AckermannModel {
  double wheelbase_m = 2.83;          // L
  double encoder_offset_m = 0.76;     // H: left rear wheel from the rear-axle centre
  double laser_ahead_front_m = 0.95;  // a (info.txt): laser ahead of the front axle
  double laser_left_m = 0.5;          // b: laser left of the centre line
  Pose2 sensor_in_robot() const { return {wheelbase_m + laser_ahead_front_m, laser_left_m, 0.0}; }
};

class AckermannOdometry {
 public:
  explicit AckermannOdometry(AckermannModel model = {}) : model_(model) {}

  // Integrates up to sample.t_s with the previous controls, then holds the sample's controls.
  // Samples not later than the current time only change the controls.
  void add(const DrsSample& sample);
  // The pose at time t_s (>= the last sample's time; earlier times return the current pose),
  // integrating with the current controls. Does not change the state.
  Odometry at(double t_s) const;

  const AckermannModel& model() const { return model_; }

 private:
  // Exact motion over dt with speed v (rear-axle centre) and steering alpha.
  Pose2 motion(double dt) const;

  AckermannModel model_;
  bool started_ = false;
  double t_s_ = 0.0;
  Pose2 pose_;
  DrsSample controls_;
};

}  // namespace parkmap
