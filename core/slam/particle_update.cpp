#include "core/slam/particle_update.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/slam/landmark_decorrelation.h"
#include "core/slam/landmark_ekf.h"
#include "core/slam/landmark_index.h"
#include "core/slam/landmark_model.h"
#include "core/slam/vehicle_size.h"

namespace parkmap {
namespace {

// The observed-this-scan keys are few (one per observation): a vector beats a set.
bool contains(const std::vector<LandmarkKey>& keys, const LandmarkKey& k) {
  return std::find(keys.begin(), keys.end(), k) != keys.end();
}

}  // namespace

template <class Model>
void update_particle(Particle& p, const MotionPrior& prior,
                     const std::vector<LandmarkObservation>& obs, const ScanStep& step,
                     std::vector<int>& association, UpdateCounts& counts) {
  constexpr int D = Model::kDim;
  using Vec = typename Model::Vec;
  using Mat = typename Model::Mat;
  using PoseJac = Eigen::Matrix<double, D, 3>;
  const SlamOptions& o = *step.options;
  association.assign(obs.size(), -1);
  const LandmarkMap before = p.landmarks;  // keeps the nodes the candidates point into alive

  Eigen::Vector3d mu(prior.mean.x, prior.mean.y, prior.mean.theta);
  Eigen::Matrix3d sigma = prior.cov;
  struct Match {
    size_t obs;
    LandmarkKey key;
    const Landmark* lm;
    bool sized;    // the observation re-centred with the landmark's size (vehicle_size.h)
    bool skipped;  // its view changed too little since the last update used: a hit only
  };
  std::vector<Match> matches;
  std::vector<size_t> fresh;
  std::vector<LandmarkKey> used;  // one landmark explains at most one observation
  for (size_t j = 0; j < obs.size(); ++j) {
    const LandmarkObservation& ob = obs[j];
    const Pose2 robot(mu.x(), mu.y(), mu.z());
    const Pose2 sensor = robot * step.mount;
    const Vec z = ob.z.head<D>();
    const Mat r = observation_noise<Model>(ob);
    const Mat h = Model::jacobian(sensor);
    struct Best {
      const Landmark* lm = nullptr;
      LandmarkKey key;
      double log_likelihood = -std::numeric_limits<double>::infinity();
      Vec nu;
      Mat s_inv;
      PoseJac g;
      bool sized = false;
    } best;
    double nearest_d2 = std::numeric_limits<double>::infinity();
    for_each_landmark_near(
        before, sensor.transform(ob.z.head<2>()), o.association_radius_m, o.index_cell_m,
        [&](const LandmarkKey& key, const Landmark& lm) {
          const Vec m = lm.mean.head<D>();
          const PoseJac g = Model::pose_jacobian(robot, sensor, m);
          Vec zc = z;
          Mat rc = r;
          bool sized = false;
          if constexpr (D == 3) {
            Eigen::Vector3d z3;
            Eigen::Matrix3d r3;
            sized = size_corrected(ob, lm, z3, r3);
            if (sized) {
              zc = z3;
              rc = r3;
            }
          }
          const Vec nu = Model::residual(zc, Model::predict(sensor, m));
          const Mat s =
              h * lm.cov.topLeftCorner<D, D>() * h.transpose() + rc + g * sigma * g.transpose();
          const Mat s_inv = s.inverse();
          const double d2 = nu.dot(s_inv * nu);
          nearest_d2 = std::min(nearest_d2, d2);
          if (d2 > o.association_gate || contains(used, key)) return;
          const double ll = -0.5 * d2 - 0.5 * std::log(std::pow(2.0 * kPi, D) * s.determinant());
          if (ll > best.log_likelihood) best = {&lm, key, ll, nu, s_inv, g, sized};
        });
    if (best.lm && o.min_view_change_rad > 0.0 &&
        view_change_rad(view_of(*best.lm, sensor.translation()),
                        {best.lm->view_bearing_rad, best.lm->view_range_m}) <
            o.min_view_change_rad) {
      matches.push_back({j, best.key, best.lm, best.sized, true});
      used.push_back(best.key);
      continue;
    }
    if (best.lm) {
      p.log_weight += best.log_likelihood;
      // FastSLAM 2.0: condition the pose on this observation before sampling.
      const Eigen::Matrix<double, 3, D> k = sigma * best.g.transpose() * best.s_inv;
      mu += k * best.nu;
      mu.z() = normalize_angle(mu.z());
      const Eigen::Matrix3d s_new = (Eigen::Matrix3d::Identity() - k * best.g) * sigma;
      sigma = 0.5 * (s_new + s_new.transpose());
      matches.push_back({j, best.key, best.lm, best.sized, false});
      used.push_back(best.key);
      continue;
    }
    // Unexplained: the particle pays p0 whether or not it may start a landmark, so that
    // rescued observations (4.1) favour the particles that can explain them.
    p.log_weight += new_landmark_log_likelihood<Model>(ob, o.association_gate);
    // Between the gates the observation is ambiguous (a landmark seen badly, or a neighbour):
    // starting a landmark there would duplicate one, so it is not used.
    if (ob.may_create && nearest_d2 > o.new_landmark_gate) fresh.push_back(j);
  }

  p.pose = sample_pose(Pose2(mu.x(), mu.y(), mu.z()), sigma, *step.rng);
  const Pose2 sensor = p.pose * step.mount;
  for (const Match& m : matches) {
    LandmarkObservation ob = obs[m.obs];
    Landmark lm = *m.lm;
    if (!m.skipped) {
      if (m.sized) size_corrected(obs[m.obs], lm, ob.z, ob.noise);
      ekf_update<Model>(lm, ob, innovation<Model>(lm, sensor, ob));
      apply_covariance_floor(lm, o.landmark_floor_along_m, o.landmark_floor_across_m,
                             o.landmark_floor_theta_rad);
      const LandmarkView view = view_of(lm, sensor.translation());
      lm.view_bearing_rad = view.bearing_rad;
      lm.view_range_m = view.range_m;
      add_measured_size(lm, obs[m.obs]);
    }
    ++lm.observations;
    lm.last_seen_s = step.t_s;
    lm.support = std::max(lm.support, ob.support);
    const LandmarkKey key = landmark_key(lm.mean, lm.id, o.index_cell_m);
    if (key != m.key) p.landmarks.erase(m.key);  // its mean moved into another cell
    p.landmarks.assign(key, lm);
    association[m.obs] = lm.id;
    ++counts.associated;
  }
  for (size_t j : fresh) {
    int& id = (*step.birth_ids)[j];
    if (id < 0) id = (*step.next_id)++;  // shared by every particle starting it: one group
    Landmark lm = new_landmark<Model>(sensor, obs[j], id, step.t_s);
    apply_covariance_floor(lm, o.landmark_floor_along_m, o.landmark_floor_across_m,
                           o.landmark_floor_theta_rad);
    const LandmarkView view = view_of(lm, sensor.translation());
    lm.view_bearing_rad = view.bearing_rad;
    lm.view_range_m = view.range_m;
    add_measured_size(lm, obs[j]);
    p.landmarks.assign(landmark_key(lm.mean, lm.id, o.index_cell_m), lm);
    association[j] = id;
    ++counts.created;
  }
}

template void update_particle<VehicleLandmarkModel>(Particle&, const MotionPrior&,
                                                    const std::vector<LandmarkObservation>&,
                                                    const ScanStep&, std::vector<int>&,
                                                    UpdateCounts&);
template void update_particle<PointLandmarkModel>(Particle&, const MotionPrior&,
                                                  const std::vector<LandmarkObservation>&,
                                                  const ScanStep&, std::vector<int>&,
                                                  UpdateCounts&);

}  // namespace parkmap
