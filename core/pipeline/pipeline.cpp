#include "core/pipeline/pipeline.h"

#include <cmath>

#include "core/mapping/map_builder.h"
#include "core/mapping/map_refinement.h"
#include "core/mapping/tree_map.h"
#include "core/pipeline/vehicle_slam_observation.h"
#include "core/slam/landmark_index.h"

namespace parkmap {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Trees replace the data-association settings with their own (tree_options.h).
SlamOptions slam_options(const Params& p) {
  SlamOptions o = p.slam;
  if (p.pipeline.landmarks == 1) {
    o.association_radius_m = p.tree.association_radius_m;
    o.new_landmark_gate = p.tree.new_landmark_gate;
    o.missed_detection_log_odds = p.tree.missed_detection_log_odds;
  }
  return o;
}

LandmarkShape landmark_shape(const Params& p) {
  if (p.pipeline.landmarks == 1) return TreeExtractor(p.tree).shape();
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
      slam_(slam_options(params), landmark_shape(params)) {
  if (params.pipeline.landmarks == 1) trees_.emplace(params.tree);
}

std::vector<LandmarkObservation> Pipeline::observations(const Detection& d,
                                                        const std::vector<Rescue>& rescued) const {
  std::vector<LandmarkObservation> out;
  for (size_t i = 0; i < d.hypotheses.size(); ++i) {
    if (!d.hypotheses[i].accepted) continue;
    out.push_back(vehicle_slam_observation(d.hypotheses[i], static_cast<int>(i), 1.0, params_.slam,
                                           params_.vehicle));
  }
  for (const Rescue& r : rescued) {
    LandmarkObservation ob =
        vehicle_slam_observation(d.hypotheses[static_cast<size_t>(r.hypothesis)], r.hypothesis,
                                 params_.mapping.rescue_noise_scale, params_.slam, params_.vehicle);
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
  const auto merged = merge_particle_hypotheses(slam_.particles(), slam_.shape(), params_.mapping);
  if (trees_) {
    map->trees = to_map_trees(merged);
  } else {
    map->vehicles = to_map_vehicles(merged, params_.vehicle);
  }
  map->params = params_;
  map->source_scans = scans_;
  return map;
}

std::shared_ptr<const Frame> Pipeline::step(const LaserScan& scan,
                                            const std::optional<Odometry>& odometry) {
  // 1. Detection (section 3).
  const auto t0 = Clock::now();
  if (trees_) {
    // Point landmarks (issue 10): the trunks replace the vehicle detection, which stays empty.
    auto points = std::make_shared<const LandmarkExtraction>(trees_->extract(scan));
    auto none = std::make_shared<Detection>();
    none->t_s = scan.t_s;
    const double extract_ms = ms_since(t0);
    return run_step(scan, odometry, std::move(none), extract_ms, std::move(points));
  }
  auto detection = std::make_shared<const Detection>(detector_.detect(scan));
  const double detect_ms = ms_since(t0);
  return run_step(scan, odometry, std::move(detection), detect_ms);
}

std::shared_ptr<const Frame> Pipeline::step(const LaserScan& scan,
                                            const std::optional<Odometry>& odometry,
                                            std::shared_ptr<const Detection> detection) {
  return run_step(scan, odometry, std::move(detection), 0.0);
}

std::shared_ptr<const Frame> Pipeline::run_step(const LaserScan& scan,
                                                const std::optional<Odometry>& odometry,
                                                std::shared_ptr<const Detection> detection,
                                                double detect_ms,
                                                std::shared_ptr<const LandmarkExtraction> points) {
  const auto t_start = Clock::now();
  auto frame = std::make_shared<Frame>();
  frame->timings.detect_ms = detect_ms;
  frame->index = scans_;
  frame->t_s = scan.t_s;
  frame->scan = std::make_shared<const LaserScan>(scan);
  frame->odometry = odometry;
  auto t0 = Clock::now();

  // 2-3. Rescue (4.1) against the map so far, then FastSLAM (2, 4).
  t0 = Clock::now();
  // The odometry links this scan to the previous one (no gap between them).
  const bool odometry_linked = odometry && previous_odometry_;
  // The rescue compares with where the known vehicles will be seen from the predicted pose:
  // the best particle's pose moved by the motion since its last update and this scan's.
  Pose2 predicted_robot = slam_.best().pose * slam_.pending_motion();
  if (odometry_linked)
    predicted_robot = predicted_robot * odometry->delta_from(*previous_odometry_);
  const Pose2 predicted_sensor = predicted_robot * scan.sensor_in_robot;
  if (!points) {
    frame->rescued = rescue_rejected(*detection, accepted_in_view(predicted_sensor),
                                     params_.mapping.similarity_threshold);
    std::erase_if(frame->rescued, [&](const Rescue& r) {
      return !rescuable(detection->hypotheses[static_cast<size_t>(r.hypothesis)].reason);
    });
  }
  const std::vector<LandmarkObservation> obs =
      points ? points->observations : observations(*detection, frame->rescued);
  if (scans_ > 0) {
    if (odometry_linked) {
      slam_.predict(odometry->delta_from(*previous_odometry_));
    } else {
      slam_.predict(std::nullopt);
    }
  }
  // Update once the robot has moved enough since the last update (always without odometry).
  const Pose2& moved = slam_.pending_motion();
  const bool update = scans_ == 0 || !odometry_linked ||
                      std::hypot(moved.x, moved.y) >= params_.slam.update_distance_m ||
                      std::abs(moved.theta) >= params_.slam.update_angle_rad;
  if (update) {
    frame->slam = slam_.update(obs, scan);
  } else {
    slam_.coast(scan.t_s);
    frame->slam.neff = slam_.effective_sample_size();
    frame->slam.best_association.assign(obs.size(), -1);
  }
  frame->updated = update;
  frame->timings.slam_ms = ms_since(t0);

  const Pose2 mean = slam_.predicted_mean_pose();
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
  if (update && !points && params_.mapping.refine_passes > 0)
    record_step(scan, odometry, odometry_linked, obs);
  ++scans_;

  // 4. Map construction (section 4), every merge_every_scans scans.
  t0 = Clock::now();
  if (!map_ || scans_ - 1 - map_index_ >= params_.mapping.merge_every_scans) {
    map_ = merge_map();
    map_index_ = scans_ - 1;
    frame->timings.map_ms = ms_since(t0);
  }

  frame->hypothesis_landmark.assign(detection->hypotheses.size(), -1);
  for (size_t j = 0; j < obs.size() && !points; ++j) {
    frame->hypothesis_landmark[static_cast<size_t>(obs[j].source)] =
        frame->slam.best_association[j];
  }
  frame->landmarks = std::move(points);
  frame->detection = std::move(detection);
  const auto& particles = slam_.particles();
  frame->particles.reserve(particles.size());
  for (const auto& p : particles) {
    frame->particles.push_back({p.pose * slam_.pending_motion(), std::exp(p.log_weight)});
  }
  frame->best_particle = slam_.best_index();
  frame->mean_pose = mean;
  frame->best_pose = slam_.best().pose * slam_.pending_motion();
  frame->sensor_pose = mean * scan.sensor_in_robot;
  frame->neff = frame->slam.neff;
  frame->resampled = frame->slam.resampled;
  frame->best_landmarks = slam_.best().landmarks;
  frame->map = map_;
  frame->map_index = map_index_;
  frame->mean_trajectory = mean_trajectory_;
  frame->best_trajectory = slam_.best().path;
  frame->timings.total_ms = detect_ms + ms_since(t_start);
  last_ = frame;
  return last_;
}

Trajectory Pipeline::smoothed_trajectory() const {
  struct Sum {
    double t = 0.0, w = 0.0, x = 0.0, y = 0.0, s = 0.0, c = 0.0;
  };
  std::vector<Sum> sums(static_cast<size_t>(scans_));
  for (const auto& p : slam_.particles()) {
    const double w = std::exp(p.log_weight);
    size_t i = 0;
    p.path.for_each([&](const TimedPose& q) {
      if (i >= sums.size()) return;
      Sum& a = sums[i++];
      a.t = q.t_s;
      a.w += w;
      a.x += w * q.pose.x;
      a.y += w * q.pose.y;
      a.s += w * std::sin(q.pose.theta);
      a.c += w * std::cos(q.pose.theta);
    });
  }
  Trajectory t;
  t.reserve(sums.size());
  for (const Sum& a : sums) {
    if (a.w <= 0.0) continue;
    t.push_back({a.t, Pose2(a.x / a.w, a.y / a.w, std::atan2(a.s, a.c))});
  }
  return t;
}

void Pipeline::record_step(const LaserScan& scan, const std::optional<Odometry>& odometry,
                           bool odometry_linked, const std::vector<LandmarkObservation>& obs) {
  RefinementStep s;
  s.scan = scans_;
  if (odometry) s.odometry = odometry_trajectory_.back().pose;
  // A scan without odometry, or after a gap, is always an update step (run_step), so a link to
  // the previous scan is a link to the previous step.
  s.linked = odometry_linked && !steps_.empty();
  s.sensor_in_robot = scan.sensor_in_robot;
  s.observations.reserve(obs.size());
  for (const LandmarkObservation& o : obs) s.observations.push_back({o.z, o.noise});
  append_refinement_step(steps_, std::move(s), params_.slam, params_.mapping);
}

MapRefinement Pipeline::refine(VehicleMap& map) const {
  if (steps_.size() < 2 || map.vehicles.empty() ||
      map.trajectory.size() != static_cast<size_t>(scans_))
    return {};
  std::vector<Pose2> poses, vehicles;
  poses.reserve(steps_.size());
  for (const auto& s : steps_) poses.push_back(map.trajectory[static_cast<size_t>(s->scan)].pose);
  for (const MapVehicle& v : map.vehicles) vehicles.push_back(v.pose);
  const MapRefinement r = refine_map(steps_, poses, vehicles, params_.slam, params_.mapping);
  for (size_t j = 0; j < map.vehicles.size(); ++j) map.vehicles[j].pose = r.vehicles[j];
  // Scans between two steps move with the step before them (the correction is rigid).
  size_t i = 0;
  for (size_t k = 0; k < map.trajectory.size(); ++k) {
    while (i + 1 < steps_.size() && static_cast<size_t>(steps_[i + 1]->scan) <= k) ++i;
    const Pose2 correction = r.step_poses[i] * poses[i].inverse();
    map.trajectory[k].pose = correction * map.trajectory[k].pose;
  }
  return r;
}

VehicleMap Pipeline::build_map(const std::string& source_log, MapRefinement* refinement) const {
  VehicleMap map = *merge_map();
  map.source_log = source_log;
  map.trajectory = smoothed_trajectory();
  if (!trees_ && params_.mapping.refine_passes > 0) {
    const auto t0 = Clock::now();
    MapRefinement r = refine(map);
    r.elapsed_ms = ms_since(t0);
    if (refinement) *refinement = std::move(r);
  }
  return map;
}

}  // namespace parkmap
