#pragma once
// FastSLAM with vehicle landmarks (paper sections 2 and 4).
#include "core/geometry/field_spec.h"

namespace parkmap {

struct SlamOptions {
  int particles = 100;
  double odom_noise_trans_per_m = 0.05;   // std of translation error per metre travelled
  double odom_noise_rot_per_rad = 0.05;   // std of rotation error per radian turned
  double odom_noise_rot_per_m = 0.01;     // std of rotation error (rad) per metre travelled
  double random_walk_trans_m = 0.2;       // laser-only mode: std per scan of translation
  double random_walk_rot_rad = 0.05;      // laser-only mode: std per scan of rotation
  double obs_sigma_xy_m = 0.15;           // observation noise of a vehicle centre
  double obs_sigma_theta_rad = 0.05;      // observation noise of a vehicle axis
  double association_gate = 9.21;         // Mahalanobis^2 gate (chi2, 3 dof ~ 97 %)
  double resample_neff_fraction = 0.5;    // resample when Neff < this * N
  double missed_detection_log_odds = -0.4;// evidence lost when expected but unseen
  double remove_log_odds = -2.0;          // landmarks below this are removed
  int seed = 1;

  template <class V>
  void visit(V& v) {
    v("particles", particles, FieldSpec{1, 5000, "", "number of FastSLAM particles"});
    v("odom_noise_trans_per_m", odom_noise_trans_per_m, FieldSpec{0.0, 1.0, "m/m", "odometry translation noise per metre"});
    v("odom_noise_rot_per_rad", odom_noise_rot_per_rad, FieldSpec{0.0, 1.0, "rad/rad", "odometry rotation noise per radian"});
    v("odom_noise_rot_per_m", odom_noise_rot_per_m, FieldSpec{0.0, 1.0, "rad/m", "odometry rotation noise per metre"});
    v("random_walk_trans_m", random_walk_trans_m, FieldSpec{0.0, 5.0, "m", "laser-only motion: translation std per scan"});
    v("random_walk_rot_rad", random_walk_rot_rad, FieldSpec{0.0, 1.0, "rad", "laser-only motion: rotation std per scan"});
    v("obs_sigma_xy_m", obs_sigma_xy_m, FieldSpec{0.01, 5.0, "m", "vehicle observation noise, centre"});
    v("obs_sigma_theta_rad", obs_sigma_theta_rad, FieldSpec{0.001, 1.0, "rad", "vehicle observation noise, axis"});
    v("association_gate", association_gate, FieldSpec{0.1, 100.0, "", "Mahalanobis squared distance gate for association"});
    v("resample_neff_fraction", resample_neff_fraction, FieldSpec{0.0, 1.0, "", "resample when Neff falls below this fraction of N"});
    v("missed_detection_log_odds", missed_detection_log_odds, FieldSpec{-10.0, 0.0, "", "log-odds lost when a landmark in view is not observed"});
    v("remove_log_odds", remove_log_odds, FieldSpec{-50.0, 0.0, "", "remove landmarks whose log-odds fall below"});
    v("seed", seed, FieldSpec{0, 2147483647, "", "random seed"});
  }
};

}  // namespace parkmap
