#include "core/pipeline/pipeline.h"

#include <cmath>

#include "core/mapping/map_builder.h"
#include "core/slam/landmark_index.h"

namespace parkmap {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

LandmarkShape vehicle_shape(const Params& p) {
  return {LandmarkKind::kVehicles, p.vehicle.length_m, p.vehicle.width_m};
}

// Reasons a rejected hypothesis may still be a vehicle hidden in part (4.1: "often due to
// occlusion"). Beams through the box, or a better overlapping hypothesis, rule it out.
bool rescuable(RejectReason r) {
  return r != RejectReason::kNone && r != RejectReason::kSeenThrough &&
         r != RejectReason::kOverlapsBetter;
}

}  // namespace

Pipeline::Pipeline(const Params& params)
    : params_(params),
      detector_(params.vehicle, params.segmentation, params.histogram, params.gating),
      slam_(params.slam, vehicle_shape(params)) {}

std::vector<LandmarkObservation> Pipeline::observations(const Detection& d,
                                                        const std::vector<Rescue>& rescued) const {
  const SlamOptions& o = params_.slam;
  auto make = [&](const VehicleHypothesis& h, int index, double scale) {
    LandmarkObservation ob;
    ob.z = {h.box.pose.x, h.box.pose.y, normalize_axis(h.box.pose.theta)};
    // The centre of a partly seen box is less certain the farther it is (beam spacing), and
    // along its axis (the true length is unknown: the visible corner fixes the centre).
    const double sxy =
        scale * (o.obs_sigma_xy_m + o.obs_sigma_xy_per_m * h.box.pose.translation().norm());
    const double sa = scale * o.obs_sigma_along_m;
    const Eigen::Matrix2d r = h.box.pose.rotation();
    ob.noise.setZero();
    ob.noise.topLeftCorner<2, 2>() =
        sxy * sxy * Eigen::Matrix2d::Identity() + sa * sa * r.col(0) * r.col(0).transpose();
    ob.noise(2, 2) = std::pow(scale * o.obs_sigma_theta_rad, 2);
    ob.support = h.support;
    ob.source = index;
    return ob;
  };
  std::vector<LandmarkObservation> out;
  for (size_t i = 0; i < d.hypotheses.size(); ++i) {
    if (d.hypotheses[i].accepted) out.push_back(make(d.hypotheses[i], static_cast<int>(i), 1.0));
  }
  for (const Rescue& r : rescued) {
    LandmarkObservation ob = make(d.hypotheses[static_cast<size_t>(r.hypothesis)], r.hypothesis,
                                  params_.mapping.rescue_noise_scale);
    ob.may_create = false;  // evidence for a known vehicle only
    out.push_back(ob);
  }
  return out;
}

std::vector<AcceptedVehicle> Pipeline::accepted_in_view(const Pose2& sensor_pose) const {
  // "Previously accepted hypotheses": the best particle's established landmarks near the
  // sensor, seen from its sensor pose (exact in that particle's frame, and always current).
  std::vector<AcceptedVehicle> out;
  const double reach = params_.histogram.range_m * std::sqrt(2.0) + params_.vehicle.length_m;
  for_each_landmark_near(slam_.best().landmarks, sensor_pose.translation(), reach,
                         params_.slam.index_cell_m, [&](const LandmarkKey&, const Landmark& lm) {
                           if (lm.observations < params_.mapping.min_observations) return;
                           const Pose2 local =
                               sensor_pose.between(Pose2(lm.mean.x(), lm.mean.y(), lm.mean.z()));
                           out.push_back({lm.id,
                                          {Pose2(local.x, local.y, normalize_axis(local.theta)),
                                           params_.vehicle.length_m, params_.vehicle.width_m}});
                         });
  return out;
}

std::shared_ptr<const VehicleMap> Pipeline::merge_map() const {
  auto map = std::make_shared<VehicleMap>();
  map->vehicles =
      to_map_vehicles(merge_particle_hypotheses(slam_.particles(), slam_.shape(), params_.mapping),
                      params_.vehicle);
  map->params = params_;
  map->source_scans = scans_;
  return map;
}

std::shared_ptr<const Frame> Pipeline::step(const LaserScan& scan,
                                            const std::optional<Odometry>& odometry) {
  const auto t_start = Clock::now();
  auto frame = std::make_shared<Frame>();
  frame->index = scans_;
  frame->t_s = scan.t_s;
  frame->scan = std::make_shared<const LaserScan>(scan);
  frame->odometry = odometry;

  // 1. Detection (section 3).
  auto t0 = Clock::now();
  auto detection = std::make_shared<Detection>(detector_.detect(scan));
  frame->timings.detect_ms = ms_since(t0);

  // 2-3. Rescue (4.1) against the map so far, then FastSLAM (2, 4).
  t0 = Clock::now();
  const Pose2 best_sensor = slam_.best().pose * scan.sensor_in_robot;
  // The rescue compares with where the known vehicles will be seen from the predicted pose:
  // the best particle's pose moved by this step's odometry.
  Pose2 predicted_sensor = best_sensor;
  if (odometry && previous_odometry_) {
    predicted_sensor =
        slam_.best().pose * odometry->delta_from(*previous_odometry_) * scan.sensor_in_robot;
  }
  frame->rescued = rescue_rejected(*detection, accepted_in_view(predicted_sensor),
                                   params_.mapping.similarity_threshold);
  std::erase_if(frame->rescued, [&](const Rescue& r) {
    return !rescuable(detection->hypotheses[static_cast<size_t>(r.hypothesis)].reason);
  });
  const std::vector<LandmarkObservation> obs = observations(*detection, frame->rescued);
  if (scans_ > 0) {
    if (odometry && previous_odometry_) {
      slam_.predict(odometry->delta_from(*previous_odometry_));
    } else {
      slam_.predict(std::nullopt);
    }
  }
  frame->slam = slam_.update(obs, scan);
  frame->timings.slam_ms = ms_since(t0);

  const Pose2 mean = slam_.mean_pose();
  mean_trajectory_.push_back({scan.t_s, mean});
  if (odometry) {
    if (!odometry_origin_) {
      odometry_origin_ = odometry->pose;
      odometry_origin_world_ = mean;
    }
    odometry_trajectory_.push_back(
        {scan.t_s, odometry_origin_world_ * odometry_origin_->between(odometry->pose)});
    previous_odometry_ = odometry;
  }
  // A gap in the odometry restarts its deltas (no motion can be taken across it).
  if (!odometry) previous_odometry_.reset();
  ++scans_;

  // 4. Map construction (section 4), every merge_every_scans scans.
  t0 = Clock::now();
  if (!map_ || scans_ - 1 - map_index_ >= params_.mapping.merge_every_scans) {
    map_ = merge_map();
    map_index_ = scans_ - 1;
    frame->timings.map_ms = ms_since(t0);
  }

  frame->hypothesis_landmark.assign(detection->hypotheses.size(), -1);
  for (size_t j = 0; j < obs.size(); ++j) {
    frame->hypothesis_landmark[static_cast<size_t>(obs[j].source)] =
        frame->slam.best_association[j];
  }
  frame->detection = std::move(detection);
  const auto& particles = slam_.particles();
  frame->particles.reserve(particles.size());
  for (const auto& p : particles) frame->particles.push_back({p.pose, std::exp(p.log_weight)});
  frame->best_particle = slam_.best_index();
  frame->mean_pose = mean;
  frame->best_pose = slam_.best().pose;
  frame->sensor_pose = mean * scan.sensor_in_robot;
  frame->neff = frame->slam.neff;
  frame->resampled = frame->slam.resampled;
  frame->best_landmarks = slam_.best().landmarks;
  frame->map = map_;
  frame->map_index = map_index_;
  frame->mean_trajectory = mean_trajectory_;
  frame->best_trajectory = slam_.best().path;
  frame->timings.total_ms = ms_since(t_start);
  last_ = frame;
  return last_;
}

VehicleMap Pipeline::build_map(const std::string& source_log) const {
  VehicleMap map = *merge_map();
  map.source_log = source_log;
  map.trajectory = mean_trajectory_.to_trajectory();
  return map;
}

}  // namespace parkmap
