#pragma once
// Options of the car park simulator: the SICK LMS 2xx scanner model, the odometry error model
// and the length of the run. Layout-independent; the scene itself comes from a Layout.
#include "core/geometry/field_spec.h"

namespace parkmap {

struct SimOptions {
  // --- Run length. scans > 0 wins over duration_s > 0; both 0: one lap of the layout's path.
  int scans = 0;
  double duration_s = 0.0;
  double start_time_s = 0.0;  // timestamp of the first scan

  // --- Scanner (SICK LMS 2xx). The mirror turns at mirror_rate_hz; 1 deg resolution is one
  // revolution per scan (75 Hz), 0.5 deg interlaces two revolutions (37.5 Hz, beams of odd
  // index come from the second revolution), 0.25 deg four (100 deg field of view only).
  double fov_deg = 180.0;
  double resolution_deg = 1.0;  // 0.25, 0.5 or 1
  double mirror_rate_hz = 75.0;
  double max_range_m = 30.0;          // farther (or no echo) is written as max range, invalid
  double range_noise_sigma_m = 0.01;  // gaussian range noise per beam
  double range_resolution_m = 0.01;   // output quantisation (cm mode); 0 = none
  bool motion_during_scan = true;     // each beam is cast from the pose at its own time
  double sensor_x_m = 0.0;            // mounting pose of the scanner in the robot frame
  double sensor_y_m = 0.0;
  double sensor_theta_rad = 0.0;

  // --- Surfaces. Dark (black, glossy) paint returns little light: a beam hitting a dark car
  // drops out with a probability growing from dark_dropout_normal (head-on) to
  // dark_dropout_grazing (parallel to the surface). Any beam drops out with random_dropout.
  double dark_dropout_normal = 0.15;
  double dark_dropout_grazing = 0.9;
  double random_dropout = 0.002;
  // Mixed pixels: where the beam footprint (beam_width_deg wide) straddles a depth edge
  // deeper than mixed_pixel_min_gap_m, with probability mixed_pixel_prob the LMS reports a
  // range between the two surfaces (a phantom point in the gap).
  double beam_width_deg = 0.25;
  double mixed_pixel_min_gap_m = 0.15;
  double mixed_pixel_prob = 0.5;
  // Kerbs are lower than the scan plane; vehicle pitch brings them in now and then: each kerb
  // is hit in a given scan with this probability.
  double kerb_hit_prob = 0.2;

  // --- Odometry (ODOM lines carry the dead-reckoned pose; truth has the true one). Per scan
  // step of true length d (m) and turn dtheta (rad), the odometer reports
  //   d'      = d (1 + odom_scale_error)   + N(0, odom_trans_sigma_per_sqrt_m^2 d)
  //   lateral =                              N(0, odom_lateral_sigma_per_sqrt_m^2 d)
  //   dtheta' = dtheta (1 + odom_rot_scale_error) + odom_yaw_bias_rad_per_m d
  //             + N(0, odom_rot_sigma_per_sqrt_m^2 d + odom_rot_sigma_per_sqrt_rad^2 |dtheta|)
  // and integrates these into the pose written in ODOM (starting at 0 0 0).
  double odom_scale_error = 0.01;
  double odom_trans_sigma_per_sqrt_m = 0.01;
  double odom_lateral_sigma_per_sqrt_m = 0.003;
  double odom_rot_scale_error = 0.01;
  double odom_yaw_bias_rad_per_m = 0.0003;
  double odom_rot_sigma_per_sqrt_m = 0.002;
  double odom_rot_sigma_per_sqrt_rad = 0.01;

  // All randomness (scanner noise, dropouts) off: beams return exact ranges. The scene
  // (car sizes, occupancy, jitter) is still drawn from the seed; odometry is left as set.
  SimOptions& noiseless_scanner() {
    range_noise_sigma_m = 0.0;
    range_resolution_m = 0.0;
    dark_dropout_normal = dark_dropout_grazing = random_dropout = 0.0;
    mixed_pixel_prob = 0.0;
    return *this;
  }
  // Odometry equal to the true motion.
  SimOptions& perfect_odometry() {
    odom_scale_error = odom_trans_sigma_per_sqrt_m = odom_lateral_sigma_per_sqrt_m = 0.0;
    odom_rot_scale_error = odom_yaw_bias_rad_per_m = 0.0;
    odom_rot_sigma_per_sqrt_m = odom_rot_sigma_per_sqrt_rad = 0.0;
    return *this;
  }

  template <class V>
  void visit(V& v) {
    v("scans", scans, FieldSpec{0, 10000000, "", "number of scans (0: use duration or one lap)"});
    v("duration_s", duration_s, FieldSpec{0.0, 1e6, "s", "run length (0: one lap of the path)"});
    v("start_time_s", start_time_s, FieldSpec{0.0, 1e10, "s", "timestamp of the first scan"});
    v("fov_deg", fov_deg, FieldSpec{10.0, 180.0, "deg", "scanner field of view"});
    v("resolution_deg", resolution_deg,
      FieldSpec{0.25, 1.0, "deg", "angular step: 0.25, 0.5 or 1"});
    v("mirror_rate_hz", mirror_rate_hz,
      FieldSpec{1.0, 200.0, "Hz", "mirror revolutions per second"});
    v("max_range_m", max_range_m, FieldSpec{1.0, 80.0, "m", "maximum range"});
    v("range_noise_sigma_m", range_noise_sigma_m, FieldSpec{0.0, 1.0, "m", "range noise std"});
    v("range_resolution_m", range_resolution_m, FieldSpec{0.0, 0.1, "m", "range quantisation"});
    v("motion_during_scan", motion_during_scan,
      FieldSpec{0, 1, "", "cast each beam from its own pose"});
    v("sensor_x_m", sensor_x_m, FieldSpec{-5.0, 5.0, "m", "scanner mount x in the robot frame"});
    v("sensor_y_m", sensor_y_m, FieldSpec{-5.0, 5.0, "m", "scanner mount y in the robot frame"});
    v("sensor_theta_rad", sensor_theta_rad,
      FieldSpec{-3.1416, 3.1416, "rad", "scanner mount heading"});
    v("dark_dropout_normal", dark_dropout_normal,
      FieldSpec{0.0, 1.0, "", "dark paint dropout, head-on"});
    v("dark_dropout_grazing", dark_dropout_grazing,
      FieldSpec{0.0, 1.0, "", "dark paint dropout, grazing"});
    v("random_dropout", random_dropout, FieldSpec{0.0, 1.0, "", "dropout probability of any beam"});
    v("beam_width_deg", beam_width_deg,
      FieldSpec{0.0, 2.0, "deg", "beam footprint (mixed pixels)"});
    v("mixed_pixel_min_gap_m", mixed_pixel_min_gap_m,
      FieldSpec{0.0, 10.0, "m", "depth edge for mixed pixels"});
    v("mixed_pixel_prob", mixed_pixel_prob,
      FieldSpec{0.0, 1.0, "", "mixed pixel probability at an edge"});
    v("kerb_hit_prob", kerb_hit_prob,
      FieldSpec{0.0, 1.0, "", "probability a kerb is in the scan plane"});
    v("odom_scale_error", odom_scale_error,
      FieldSpec{-0.2, 0.2, "", "systematic distance scale error"});
    v("odom_trans_sigma_per_sqrt_m", odom_trans_sigma_per_sqrt_m,
      FieldSpec{0.0, 1.0, "m/sqrt(m)", "distance noise"});
    v("odom_lateral_sigma_per_sqrt_m", odom_lateral_sigma_per_sqrt_m,
      FieldSpec{0.0, 1.0, "m/sqrt(m)", "lateral slip noise"});
    v("odom_rot_scale_error", odom_rot_scale_error,
      FieldSpec{-0.2, 0.2, "", "systematic turn scale error"});
    v("odom_yaw_bias_rad_per_m", odom_yaw_bias_rad_per_m,
      FieldSpec{-0.1, 0.1, "rad/m", "heading drift per metre"});
    v("odom_rot_sigma_per_sqrt_m", odom_rot_sigma_per_sqrt_m,
      FieldSpec{0.0, 1.0, "rad/sqrt(m)", "heading noise per metre"});
    v("odom_rot_sigma_per_sqrt_rad", odom_rot_sigma_per_sqrt_rad,
      FieldSpec{0.0, 1.0, "rad/sqrt(rad)", "heading noise per radian"});
  }
};

}  // namespace parkmap
