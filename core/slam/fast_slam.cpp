#include "core/slam/fast_slam.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/slam/landmark_index.h"
#include "core/slam/landmark_model.h"
#include "core/slam/particle_update.h"
#include "core/slam/resampling.h"
#include "core/slam/visibility.h"

namespace parkmap {
FastSlam::FastSlam(const SlamOptions& options, const LandmarkShape& shape)
    : options_(options), shape_(shape), rng_(static_cast<uint64_t>(options.seed)) {
  const int n = std::max(1, options_.particles);
  particles_.resize(static_cast<size_t>(n));
  for (auto& p : particles_) p.log_weight = -std::log(static_cast<double>(n));
}

void FastSlam::predict(const std::optional<Pose2>& odometry_delta) {
  if (odometry_delta && measured_) {
    predict_measured(
        {*odometry_delta, odometry_motion_prior(Pose2(), *odometry_delta, options_).cov});
  } else if (odometry_delta) {
    odometry_motion_ = odometry_motion_ * *odometry_delta;
    has_odometry_motion_ = true;
  } else {
    ++random_walk_steps_;
  }
}

void FastSlam::make_pending_measured() {
  if (measured_) return;
  measured_cov_ = has_odometry_motion_
                      ? odometry_motion_prior(Pose2(), odometry_motion_, options_).cov
                      : Eigen::Matrix3d::Zero();
  measured_ = true;
}

void FastSlam::predict_measured(const MotionEstimate& motion) {
  make_pending_measured();
  const MotionEstimate sum = compose_motion({odometry_motion_, measured_cov_}, motion);
  odometry_motion_ = sum.delta;
  measured_cov_ = sum.cov;
  has_odometry_motion_ = true;
}

void FastSlam::replace_pending_motion(const MotionEstimate& motion) {
  odometry_motion_ = motion.delta;
  measured_cov_ = motion.cov;
  measured_ = true;
  has_odometry_motion_ = true;
}

void FastSlam::coast(double t_s) {
  for (auto& p : particles_) p.path.push_back({t_s, p.pose * odometry_motion_});
}

void FastSlam::count_evidence(Particle& p, const Pose2& sensor, const LaserScan& scan,
                              SlamUpdate& stats) const {
  struct Near {
    LandmarkKey key;
    const Landmark* lm;
    AngularExtent extent;
  };
  const auto hit = [&](double lo) {
    return std::min(options_.max_log_odds, lo + options_.hit_log_odds);
  };
  const LandmarkMap before = p.landmarks;  // keeps the pointed-to nodes alive while editing
  // Scratch lists kept from call to call (per thread): this runs for every particle at every
  // evidence step, and growing fresh vectors was a tenth of the run's allocations (session 6 of
  // tests/bench/profile.md).
  thread_local std::vector<Near> near;
  thread_local std::vector<std::pair<LandmarkKey, const Landmark*>> far;
  thread_local std::vector<AngularExtent> nearer;
  near.clear();
  far.clear();
  nearer.clear();
  // Hits are counted out to the scan's range, misses only within evidence_range_m. A landmark
  // whose centre lies farther than evidence_range_m + half its diagonal has its nearest point
  // beyond evidence_range_m (triangle inequality), so it sorts after every landmark that can be
  // missed and never occludes one: it needs no angular extent, only the hit test (profile note 2
  // in tests/bench/profile.md; the result is the same).
  const double reach = std::max(scan.max_range_m, options_.evidence_range_m) + shape_.length_m;
  const double miss_reach =
      options_.evidence_range_m + 0.5 * std::hypot(shape_.length_m, shape_.width_m);
  // sensor.between(world) = inverse * world, with the inverse's sin/cos once per particle
  // instead of twice per landmark (two of the three sincos per landmark in the profile of
  // session 6).
  const PoseFrame inverse(sensor.inverse());
  for_each_landmark_near(before, sensor.translation(), reach, options_.index_cell_m,
                         [&](const LandmarkKey& k, const Landmark& lm) {
                           if ((lm.mean.head<2>() - sensor.translation()).norm() > miss_reach) {
                             far.emplace_back(k, &lm);
                             return;
                           }
                           const Pose2 world(lm.mean.x(), lm.mean.y(),
                                             lm.dim == 3 ? lm.mean.z() : 0.0);
                           const Pose2 local = inverse * world;
                           const OrientedBox box{local, shape_.length_m, shape_.width_m};
                           near.push_back({k, &lm, angular_extent(box)});
                         });
  for (const auto& [key, lm] : far) {
    if (lm->last_seen_s <= evidence_t_s_) continue;
    const double log_odds = hit(lm->log_odds);
    if (log_odds != lm->log_odds) {
      Landmark changed = *lm;
      changed.log_odds = log_odds;
      p.landmarks.assign(key, changed);
    }
  }
  // Nearest first: each landmark is tested against the extents of those in front of it.
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) {
    return a.extent.near_m < b.extent.near_m ||
           (a.extent.near_m == b.extent.near_m && a.key < b.key);
  });
  for (const Near& n : near) {
    const Landmark& lm = *n.lm;
    double log_odds = lm.log_odds;
    if (lm.last_seen_s > evidence_t_s_) {
      log_odds = hit(log_odds);
    } else if (n.extent.centre_range_m <= options_.evidence_range_m &&
               unobstructed_fraction(scan, n.extent, nearer, options_.occlusion_margin_m) >= 0.5) {
      log_odds += options_.missed_detection_log_odds;
    }
    nearer.push_back(n.extent);
    if (log_odds < options_.remove_log_odds) {
      p.landmarks.erase(n.key);
      ++stats.removed;
    } else if (log_odds != lm.log_odds) {
      Landmark changed = lm;
      changed.log_odds = log_odds;
      p.landmarks.assign(n.key, changed);
    }
  }
}

SlamUpdate FastSlam::update(const std::vector<LandmarkObservation>& observations,
                            const LaserScan& scan) {
  SlamUpdate stats;
  const double t_s = scan.t_s;
  const Pose2 mean_before = predicted_mean_pose();
  const bool evidence_due =
      first_update_ ||
      std::hypot(mean_before.x - evidence_pose_.x, mean_before.y - evidence_pose_.y) >=
          options_.evidence_step_m ||
      std::abs(angle_diff(mean_before.theta, evidence_pose_.theta)) >= options_.evidence_step_rad;
  first_update_ = false;

  std::vector<int> birth_ids(observations.size(), -1);
  const ScanStep step{&options_, scan.sensor_in_robot, t_s, &birth_ids, &next_id_, &rng_};
  UpdateCounts counts;
  std::vector<std::vector<int>> associations(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) {
    Particle& p = particles_[i];
    MotionPrior prior;  // no motion before the first scan: the pose is known (the origin)
    prior.mean = p.pose;
    if (measured_) {
      // A measured motion: its gaussian carried into the world by the particle's heading.
      prior.mean = p.pose * odometry_motion_;
      prior.cov = motion_covariance_in_world(p.pose, measured_cov_);
      if (random_walk_steps_ > 0) {
        prior.cov += random_walk_steps_ * random_walk_prior(prior.mean, options_).cov;
      }
      if (!options_.improved_proposal) {
        prior.mean = sample_pose(prior.mean, prior.cov, rng_);
        prior.cov.setZero();
      }
    } else if (!options_.improved_proposal) {
      // FastSLAM 1.0: draw from the motion model itself; the update then only weighs.
      if (has_odometry_motion_) {
        prior.mean = sample_odometry_motion(prior.mean, odometry_motion_, options_, rng_);
      }
      for (int k = 0; k < random_walk_steps_; ++k) {
        prior.mean = sample_random_walk(prior.mean, options_, rng_);
      }
    } else {
      if (has_odometry_motion_) prior = odometry_motion_prior(p.pose, odometry_motion_, options_);
      if (random_walk_steps_ > 0) {
        prior.cov += random_walk_steps_ * random_walk_prior(prior.mean, options_).cov;
      }
    }
    if (shape_.kind == LandmarkKind::kTrees) {
      update_particle<PointLandmarkModel>(p, prior, observations, step, associations[i], counts);
    } else {
      update_particle<VehicleLandmarkModel>(p, prior, observations, step, associations[i], counts);
    }
    if (evidence_due) count_evidence(p, p.pose * scan.sensor_in_robot, scan, stats);
    p.path.push_back({t_s, p.pose});
  }
  has_odometry_motion_ = false;
  odometry_motion_ = Pose2();
  measured_ = false;
  measured_cov_.setZero();
  random_walk_steps_ = 0;
  stats.associated = counts.associated;
  stats.created = counts.created;
  if (evidence_due) {
    stats.evidence_steps = 1;
    evidence_t_s_ = t_s;
    evidence_pose_ = mean_before;
  }

  std::vector<double> log_w(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) log_w[i] = particles_[i].log_weight;
  normalize_log_weights(log_w);
  for (size_t i = 0; i < particles_.size(); ++i) particles_[i].log_weight = log_w[i];
  best_ = static_cast<size_t>(std::max_element(log_w.begin(), log_w.end()) - log_w.begin());
  stats.best_association = associations[best_];
  stats.neff = parkmap::effective_sample_size(log_w);
  if (stats.neff < options_.resample_neff_fraction * static_cast<double>(particles_.size())) {
    resample();
    stats.resampled = true;
  }
  return stats;
}

void FastSlam::resample() {
  std::vector<double> log_w(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) log_w[i] = particles_[i].log_weight;
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng_);
  const std::vector<int> ancestors = low_variance_resample(log_w, u);
  std::vector<Particle> next;
  next.reserve(particles_.size());
  const double equal = -std::log(static_cast<double>(particles_.size()));
  size_t new_best = 0;
  bool best_found = false;
  for (size_t i = 0; i < ancestors.size(); ++i) {
    const size_t a = static_cast<size_t>(ancestors[i]);
    next.push_back(particles_[a]);  // O(1) for the map, one chunk for the path
    next.back().log_weight = equal;
    if (!best_found && a == best_) {
      new_best = i;
      best_found = true;
    }
  }
  particles_ = std::move(next);
  best_ = new_best;  // the best has weight >= 1/N, so low-variance resampling always keeps it
}

Pose2 FastSlam::mean_pose() const {
  double x = 0.0, y = 0.0, s = 0.0, c = 0.0;
  for (const auto& p : particles_) {
    const double w = std::exp(p.log_weight);
    x += w * p.pose.x;
    y += w * p.pose.y;
    s += w * std::sin(p.pose.theta);
    c += w * std::cos(p.pose.theta);
  }
  return {x, y, std::atan2(s, c)};
}

Pose2 FastSlam::predicted_mean_pose() const {
  double x = 0.0, y = 0.0, s = 0.0, c = 0.0;
  for (const auto& p : particles_) {
    const double w = std::exp(p.log_weight);
    const Pose2 q = p.pose * odometry_motion_;
    x += w * q.x;
    y += w * q.y;
    s += w * std::sin(q.theta);
    c += w * std::cos(q.theta);
  }
  return {x, y, std::atan2(s, c)};
}

double FastSlam::effective_sample_size() const {
  std::vector<double> log_w;
  log_w.reserve(particles_.size());
  for (const auto& p : particles_) log_w.push_back(p.log_weight);
  return parkmap::effective_sample_size(log_w);
}

}  // namespace parkmap
