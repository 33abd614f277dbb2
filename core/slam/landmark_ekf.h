#pragma once
// The per-landmark EKF of FastSLAM (Montemerlo et al., cited in section 4 of the paper), written
// once for every landmark kind of landmark_model.h. Each particle conditions on its own robot
// pose, so a landmark update involves that landmark only: O(dim^3), independent of the map.
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>

#include "core/geometry/angle.h"
#include "core/geometry/pose2.h"
#include "core/landmark/observation.h"
#include "core/slam/landmark.h"

namespace parkmap {

template <class Model>
struct Innovation {
  typename Model::Vec nu;       // z - h(s, m), angles wrapped
  typename Model::Mat h;        // dh/dm
  typename Model::Mat s_inv;    // inverse of S = H P H^T + R
  double mahalanobis2 = 0.0;    // nu^T S^-1 nu
  double log_likelihood = 0.0;  // log N(nu; 0, S)
};

template <class Model>
typename Model::Mat observation_noise(const LandmarkObservation& obs) {
  return obs.noise.topLeftCorner<Model::kDim, Model::kDim>();
}

// Innovation of observing `lm` as `obs` from the sensor pose `sensor` (world frame).
template <class Model>
Innovation<Model> innovation(const Landmark& lm, const Pose2& sensor,
                             const LandmarkObservation& obs) {
  constexpr int D = Model::kDim;
  using Vec = typename Model::Vec;
  using Mat = typename Model::Mat;
  const Vec m = lm.mean.head<D>();
  const Mat p = lm.cov.topLeftCorner<D, D>();
  Innovation<Model> in;
  in.h = Model::jacobian(sensor);
  in.nu = Model::residual(obs.z.head<D>(), Model::predict(sensor, m));
  const Mat s = in.h * p * in.h.transpose() + observation_noise<Model>(obs);
  in.s_inv = s.inverse();
  in.mahalanobis2 = in.nu.dot(in.s_inv * in.nu);
  in.log_likelihood =
      -0.5 * in.mahalanobis2 - 0.5 * std::log(std::pow(2.0 * kPi, D) * s.determinant());
  return in;
}

// The EKF correction m += K nu, P = (I - K H) P (I - K H)^T + K R K^T (Joseph form: stays
// symmetric positive definite), K = P H^T S^-1.
template <class Model>
void ekf_update(Landmark& lm, const LandmarkObservation& obs, const Innovation<Model>& in) {
  constexpr int D = Model::kDim;
  using Mat = typename Model::Mat;
  const Mat p = lm.cov.topLeftCorner<D, D>();
  const Mat k = p * in.h.transpose() * in.s_inv;
  const Mat ikh = Mat::Identity() - k * in.h;
  const Mat p_new = ikh * p * ikh.transpose() + k * observation_noise<Model>(obs) * k.transpose();
  lm.mean.head<D>() = Model::normalize(lm.mean.head<D>() + k * in.nu);
  lm.cov.topLeftCorner<D, D>() = 0.5 * (p_new + p_new.transpose());
}

// A landmark started from `obs`: m = h^-1(s, z), P = G R G^T with G = dm/dz.
template <class Model>
Landmark new_landmark(const Pose2& sensor, const LandmarkObservation& obs, int id, double t_s) {
  constexpr int D = Model::kDim;
  using Mat = typename Model::Mat;
  Landmark lm;
  lm.id = id;
  lm.dim = D;
  lm.mean.head<D>() = Model::invert(sensor, obs.z.head<D>());
  const Mat g = Model::init_jacobian(sensor);
  lm.cov.topLeftCorner<D, D>() = g * observation_noise<Model>(obs) * g.transpose();
  lm.observations = 1;
  lm.first_seen_s = lm.last_seen_s = t_s;
  lm.support = obs.support;
  return lm;
}

// log p0, the likelihood credited to an observation that starts a new landmark: the density of
// an innovation exactly on the association gate, with S = 2R (a landmark seen once plus a new
// observation). Particles that explain an observation by a known landmark better than the gate
// thus gain weight over those that must invent one.
template <class Model>
double new_landmark_log_likelihood(const LandmarkObservation& obs, double gate_mahalanobis2) {
  constexpr int D = Model::kDim;
  const typename Model::Mat s = 2.0 * observation_noise<Model>(obs);
  return -0.5 * gate_mahalanobis2 - 0.5 * std::log(std::pow(2.0 * kPi, D) * s.determinant());
}

}  // namespace parkmap
