#include "core/pipeline/pipeline.h"

#include <cmath>

#include "core/mapping/map_builder.h"
#include "core/mapping/map_refinement.h"
#include "core/mapping/tree_map.h"
#include "core/pipeline/motion_source.h"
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
// occlusion"). Beams through the box, a better overlapping hypothesis, or structure (issue 19:
// a wall is seen more of, not less) rule it out.
bool rescuable(RejectReason r) {
  return r != RejectReason::kNone && r != RejectReason::kSeenThrough &&
         r != RejectReason::kOverlapsBetter && !is_structure(r);
}

}  // namespace

Pipeline::Pipeline(const Params& params)
    : params_(params),
      detector_(params.vehicle, params.segmentation, params.histogram, params.gating,
                params.structure),
      slam_(slam_options(params), landmark_shape(params)),
      structure_context_(params.structure, params.scanmatch) {
  if (params.pipeline.landmarks == 1) trees_.emplace(params.tree);
  if (params.slam.motion != static_cast<int>(MotionSource::kOdometry))
    laser_.emplace(params.scanmatch, params.slam);
  if (!trees_ && params.mapping.refine_passes > 0 && params.mapping.refine_scan_links)
    scan_links_.emplace(params.scanmatch);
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

std::vector<AcceptedVehicle> Pipeline::accepted_in_view(const Pose2& sensor_pose,
                                                        int min_observations) const {
  // "Previously accepted hypotheses": the best particle's established landmarks near the
  // sensor, seen from its sensor pose (exact in that particle's frame, and always current).
  std::vector<AcceptedVehicle> out;
  const double reach = params_.histogram.range_m * std::sqrt(2.0) + params_.vehicle.length_m;
  for_each_landmark_near(slam_.best().landmarks, sensor_pose.translation(), reach,
                         params_.slam.index_cell_m, [&](const LandmarkKey&, const Landmark& lm) {
                           if (lm.observations < min_observations) return;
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
  const auto merged = merge_particle_hypotheses(
      slam_.particles(), slam_.shape(), params_.mapping,
      params_.mapping.confirmations_per_observation > 0 ? &confirmed_ : nullptr);
  if (trees_) {
    map->trees = to_map_trees(merged);
  } else {
    map->vehicles = to_map_vehicles(merged, params_.vehicle, params_.mapping.measured_size,
                                    {params_.gating.van_min_width_m, params_.gating.van_length_m});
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
  const bool laser_only = laser_ && motion_source(params_.slam.motion, odometry.has_value(),
                                                  odometry_linked) == MotionSource::kScanMatching;
  // Laser only, the match is this step's motion, so it comes first: the rescue predicts with it.
  if (laser_only) {
    LaserMotionStep m = laser_->laser_only(scan);
    laser_measured_ = m.motion.has_value();
    if (scans_ > 0) {
      if (m.motion) {
        slam_.predict_measured(*m.motion);
      } else {
        slam_.predict(std::nullopt);
      }
    }
    frame->scan_match = m.match;
    frame->scan_match_used = m.used;
    frame->scan_match_ms = m.match_ms;
  }
  // The rescue compares with where the known vehicles will be seen from the predicted pose:
  // the best particle's pose moved by the motion since its last update and this scan's.
  Pose2 predicted_robot = slam_.best().pose * slam_.pending_motion();
  if (odometry_linked && !laser_only)
    predicted_robot = predicted_robot * odometry->delta_from(*previous_odometry_);
  const Pose2 predicted_sensor = predicted_robot * scan.sensor_in_robot;
  // Structure (issue 19): what recent scans saw inside an accepted box rules it out. The
  // recent scans are placed by the odometry (or the laser odometry) where the scan has it,
  // corrected by their own scan matching (StructureContext::placed): over a few metres that is
  // far more precise relative to now than the best particle, which changes from scan to scan by
  // the particles' spread.
  // The odometry's and the laser odometry's poses are in different frames: a change from one to
  // the other starts the context afresh.
  const std::optional<ContextMotion> context_motion = context_pose(odometry);
  if (!context_motion || context_motion->scan_matched != context_scan_matched_)
    structure_context_.clear();
  if (context_motion) context_scan_matched_ = context_motion->scan_matched;
  const std::optional<Pose2> context_robot =
      context_motion ? std::optional<Pose2>(structure_context_.placed(context_motion->pose))
                     : std::nullopt;
  if (!points && context_robot && structure_context_.applies_to(*detection)) {
    auto checked = std::make_shared<Detection>(*detection);
    structure_context_.check(*checked, *context_robot * scan.sensor_in_robot, params_.gating);
    detection = std::move(checked);
  }
  if (!points) {
    frame->rescued = rescue_rejected(
        *detection, accepted_in_view(predicted_sensor, params_.mapping.min_observations),
        params_.mapping.similarity_threshold);
    std::erase_if(frame->rescued, [&](const Rescue& r) {
      return !rescuable(detection->hypotheses[static_cast<size_t>(r.hypothesis)].reason);
    });
  }
  const std::vector<LandmarkObservation> obs =
      points ? points->observations : observations(*detection, frame->rescued);
  const bool update = move(scan, odometry, odometry_linked, *frame);
  if (update) {
    frame->slam = slam_.update(obs, scan);
    if (laser_) laser_->updated();
  } else {
    // Between updates the accepted hypotheses confirm the landmarks they fall on (the best
    // particle's, seen from its predicted pose): evidence the map counts, not the filter.
    if (!points && params_.mapping.confirmations_per_observation > 0 &&
        detection->accepted_count() > 0) {
      confirmed_.add(confirmed_vehicles(*detection, accepted_in_view(predicted_sensor, 1),
                                        params_.mapping.similarity_threshold));
    }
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
  if (!points && context_robot) {
    structure_context_.remember(*frame->detection, *context_robot * scan.sensor_in_robot,
                                params_.gating.inner_ratio * params_.vehicle.length_m);
    structure_context_.add(scan, context_motion->pose, context_motion->scan_matched);
  }
  frame->sensor_pose = mean * scan.sensor_in_robot;
  frame->neff = frame->slam.neff;
  frame->resampled = frame->slam.resampled;
  frame->best_landmarks = slam_.best().landmarks;
  frame->map = map_;
  frame->map_index = map_index_;
  frame->scan_link = scan_link_;
  frame->rejected_links = rejected_links_;
  if (tracker_ && tracker_->started()) {
    frame->saved_tracking = tracker_->tracking();
    frame->saved_transforms = saved_transforms_;
  }
  frame->mean_trajectory = mean_trajectory_;
  frame->best_trajectory = slam_.best().path;
  frame->timings.total_ms = detect_ms + ms_since(t_start);
  last_ = frame;
  return last_;
}

std::optional<Pipeline::ContextMotion> Pipeline::context_pose(
    const std::optional<Odometry>& odometry) const {
  // The odometry's pose in its own frame is continuous while the odometry is; the frame of the
  // poses does not matter to the context, only their relative motion.
  if (odometry && previous_odometry_) return ContextMotion{odometry->pose, false};
  if (laser_ && !odometry) return ContextMotion{laser_->pose(), true};
  return std::nullopt;
}

bool Pipeline::move(const LaserScan& scan, const std::optional<Odometry>& odometry,
                    bool odometry_linked, Frame& frame) {
  const bool laser_only = frame.scan_match.has_value();
  if (scans_ > 0 && !laser_only) {
    if (odometry_linked) {
      const Pose2 delta = odometry->delta_from(*previous_odometry_);
      slam_.predict(delta);
      if (laser_) laser_->add_odometry(delta);
    } else {
      slam_.predict(std::nullopt);
    }
  }
  // Update once the robot has moved enough since the last update; without a measured motion
  // (no odometry and no scan matching) at every scan. Laser only, a rejected match still has
  // the velocity filter's motion.
  const Pose2& moved = slam_.pending_motion();
  const bool measured = odometry_linked || (laser_only && laser_measured_);
  const bool update = scans_ == 0 || !measured ||
                      std::hypot(moved.x, moved.y) >= params_.slam.update_distance_m ||
                      std::abs(moved.theta) >= params_.slam.update_angle_rad;
  // Fused: matched at update steps only, from the odometry's guess.
  if (update && laser_ && odometry_linked &&
      motion_source(params_.slam.motion, odometry.has_value(), odometry_linked) ==
          MotionSource::kFused) {
    LaserMotionStep m = laser_->fused(scan);
    if (m.motion) slam_.replace_pending_motion(*m.motion);
    frame.scan_match = m.match;
    frame.scan_match_used = m.motion.has_value();
    frame.scan_match_ms = m.match_ms;
  }
  return update;
}

}  // namespace parkmap
