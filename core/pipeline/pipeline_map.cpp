// Pipeline's end-of-run products: the smoothed trajectory, the refinement steps and the final
// map (pipeline.h); apart from pipeline.cpp's per-scan step.
#include <algorithm>
#include <chrono>

#include "core/graph/long_links.h"
#include "core/graph/loop_closure.h"
#include "core/mapping/map_builder.h"
#include "core/mapping/map_refinement.h"
#include "core/pipeline/map_checks.h"
#include "core/pipeline/motion_source.h"
#include "core/pipeline/pipeline.h"
#include "core/revisit/saved_map_start.h"

namespace parkmap {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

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
  // Where scan matching moved the filter (fused or laser only), the laser odometry's path links
  // the steps. Its frame is not the odometry's, so a step is linked only to a step of the same
  // kind (auto: odometry where the log has it, scan matching across its gaps).
  // With scan links the scan matching has its own factors, so the steps keep the wheel
  // odometry's (which the fused chain would count twice).
  const bool by_laser = !scan_links_ && laser_ &&
                        motion_source(params_.slam.motion, odometry.has_value(), odometry_linked) !=
                            MotionSource::kOdometry;
  if (by_laser) {
    s.odometry = laser_->pose();
    s.linked = !steps_.empty() && last_step_by_laser_;
  } else if (last_step_by_laser_) {
    s.linked = false;
  }
  last_step_by_laser_ = by_laser;
  s.sensor_in_robot = scan.sensor_in_robot;
  s.observations.reserve(obs.size());
  for (const LandmarkObservation& o : obs)
    s.observations.push_back({o.z, o.noise, o.anchor_x, o.length_m, o.length_measured});
  if (scan_links_) {
    const std::optional<Pose2> linked_odometry = s.linked ? s.odometry : std::optional<Pose2>();
    s.scan_link = scan_links_->link(scan, linked_odometry, mean_trajectory_.back().pose);
    if (params_.loop.enabled || audits(params_) || saved_)
      s.scan_points = scan_links_->last_points();
    scan_link_ = make_scan_link_view(scans_, scan_links_->last_match(), s.scan_link.has_value(),
                                     *scan_links_->last_points(), scan_links_->submap(),
                                     scan_links_->last_in_submap(), mean_trajectory_.back().pose);
    if (scan_link_->rejected()) {
      auto rejected = std::make_shared<std::vector<int64_t>>(*rejected_links_);
      rejected->push_back(scans_);
      rejected_links_ = std::move(rejected);
    }
  }
  const int64_t index = s.scan;
  const size_t before = steps_.size();
  append_refinement_step(steps_, std::move(s), params_.slam, params_.mapping);
  // Not folded into the previous keyframe: the next link starts from this step.
  if (scan_links_ && steps_.back()->scan == index) scan_links_->kept();
  // A new step (not folded into a keyframe) is tracked live: placed by the filter's mean pose
  // now (what the live map is built along), predicted along the motion factors' dead reckoning
  // (the scan link, else the odometry, else the mean pose's motion), as localise_steps does
  // along their path.
  if (tracker_ && steps_.size() > before) {
    const auto t0 = std::chrono::steady_clock::now();
    const RefinementStep& now = *steps_.back();
    const Pose2& mean = mean_trajectory_.back().pose;
    if (before == 0) {
      tracked_path_ = mean;
    } else if (now.scan_link) {
      tracked_path_ = tracked_path_ * now.scan_link->delta;
    } else if (now.linked && steps_[before - 1]->odometry && now.odometry) {
      tracked_path_ = tracked_path_ * steps_[before - 1]->odometry->between(*now.odometry);
    } else {
      tracked_path_ = tracked_path_ * tracker_->tracking().run_pose.between(mean);
    }
    tracker_->step(mean, tracked_path_, now.scan_points.get(), *saved_);
    tracker_->set_step_ms(ms_since(t0));
    saved_transforms_.push_back({scan.t_s, tracker_->tracking().run_to_saved});
  }
}

void Pipeline::localise_in(std::shared_ptr<const SavedMapStructure> saved, bool track_live) {
  saved_ = std::move(saved);
  tracker_.reset();
  saved_transforms_ = SharedPath();
  if (saved_ && track_live && saved_->initial_pose)
    tracker_.emplace(*saved_->initial_pose, params_.scanmatch, params_.slam, params_.revisit);
}

MapRefinement Pipeline::refine(VehicleMap& map) const {
  if (steps_.size() < 2 || (map.vehicles.empty() && !params_.mapping.refine_from_odometry) ||
      map.trajectory.size() != static_cast<size_t>(scans_))
    return {};
  std::vector<Pose2> poses, vehicles;
  poses.reserve(steps_.size());
  for (const auto& s : steps_) poses.push_back(map.trajectory[static_cast<size_t>(s->scan)].pose);
  for (const MapVehicle& v : map.vehicles) vehicles.push_back(v.pose);
  // `poses` stay in the run's frame (the correction of the scans between steps below is
  // measured from them); the refinement starts from `start`, in the world frame of the output:
  // the run's, or a saved map's (issue 20), where the steps are localised first.
  std::vector<Pose2> start = poses;
  std::vector<PosePrior> priors;
  SavedMapStart saved;
  if (saved_) {
    saved = start_in_saved_map(steps_, poses, *saved_, params_);
    // Not found (an unknown start refused as ambiguous): the caller reports it; the run's own
    // frame stays.
    if (saved.transform) {
      for (Pose2& p : start) p = *saved.transform * p;
      for (Pose2& v : vehicles) v = *saved.transform * v;
      priors = saved.localisation.priors;
    }
  }
  // Loop closures (issue 18), searched from the path of the motion factors (odometry and scan
  // links), then again from that path corrected by the closures found; the long links
  // (long_links.h) from the first of those paths.
  std::vector<LoopClosure> closures;  // for the graph: long links and loop closures
  std::vector<LoopClosure> loop_closures;
  LoopClosureSearch loops;
  // The motion factors' choice of start, when their last solve had the final closures.
  std::optional<bool> fused_start;
  if (params_.loop.enabled && scan_links_) {
    std::vector<std::shared_ptr<const ScanPoints>> points;
    points.reserve(steps_.size());
    for (const auto& s : steps_) points.push_back(s->scan_points);
    for (int round = 0; round < params_.loop.rounds; ++round) {
      bool fused = false;
      const std::vector<Pose2> path = motion_only_path(steps_, start, params_.slam, params_.mapping,
                                                       closures, params_.loop, &fused, priors);
      LoopClosureSearch found =
          find_loop_closures(points, path, params_.scanmatch, params_.loop, loop_closures);
      loop_closures.insert(loop_closures.end(), found.accepted.begin(), found.accepted.end());
      if (round == 0) {
        LoopClosureSearch links = find_long_links(points, path, params_.scanmatch, params_.loop);
        for (LoopClosure& c : links.accepted) c.long_link = true;
        found.merge(links);
        found.accepted.insert(found.accepted.end(), links.accepted.begin(), links.accepted.end());
      }
      loops.merge(found);
      closures.insert(closures.end(), found.accepted.begin(), found.accepted.end());
      fused_start = found.accepted.empty() ? std::optional<bool>(fused) : std::nullopt;
      if (found.accepted.empty()) break;
    }
  }
  MapRefinement r =
      refine_map(steps_, start, vehicles, params_.slam, params_.mapping, closures, params_.loop,
                 fused_start, priors, measured_lengths(map.vehicles, params_.mapping));
  if (params_.mapping.rebuild_from_path) {
    // The audit first drops what the refined path shows the filter's map got wrong (copies of
    // cars a bay along, a box off along its axis from a car's place), so that the rebuild lands
    // their observations on new vehicles where the cars are; the audit below checks those.
    // Audited only after the rebuild, such a box kept its car's observations and was dropped
    // afterwards, the car with it (the big garage, filter seed 6: a box 1.5 m from a car's place
    // along its axis; recall 0.83). The refinement runs once, in the rebuild, for both.
    const bool dropped = audits(params_) && drop_audited(steps_, params_, vehicles, map, r) > 0;
    rebuild_from_path(steps_, params_, closures, priors, map, r, start, vehicles, dropped);
  }
  if (audits(params_)) audit_map(steps_, params_, start, vehicles, closures, priors, map, r);
  if (params_.mapping.refine_duplicate_overlap >= 0.0)
    merge_duplicates(steps_, params_, closures, priors, map, r);
  if (saved_) r.saved_map = std::move(saved);
  // The closures the graph dropped are refused candidates too (for drawing).
  for (const LoopClosure& c : closures) {
    const bool kept = std::any_of(r.closures.begin(), r.closures.end(), [&](const LoopClosure& k) {
      return k.from == c.from && k.to == c.to;
    });
    if (!kept) loops.refused.push_back({c.from, c.to, -1, -1, c.score, "inconsistent"});
  }
  const auto scan_of = [&](int step) { return steps_[static_cast<size_t>(step)]->scan; };
  for (LoopClosure& c : r.closures) {
    c.from_scan = scan_of(c.from);
    c.to_scan = scan_of(c.to);
  }
  for (LoopCandidate& c : loops.refused) {
    c.from_scan = scan_of(c.from);
    c.to_scan = scan_of(c.to);
  }
  r.loops = std::move(loops);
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
  MapRefinement r;
  if (!trees_ && params_.mapping.refine_passes > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    r = refine(map);
    r.elapsed_ms = ms_since(t0);
  }
  // In a saved map's frame without a refinement to localise (too short a run, or refinement
  // off): the run's frame moved to the given start; an unknown one cannot be found.
  if (saved_ && r.steps == 0) {
    if (saved_->initial_pose) {
      for (MapVehicle& v : map.vehicles) {
        v.pose = *saved_->initial_pose * v.pose;
        v.pose.theta = normalize_axis(v.pose.theta);
      }
      for (TimedPose& p : map.trajectory) p.pose = *saved_->initial_pose * p.pose;
      r.saved_map = SavedMapStart{};
      r.saved_map->transform = saved_->initial_pose;
    } else {
      r.saved_map = SavedMapStart{};
      r.saved_map->relocalised = true;
      r.saved_map->relocalisation.refused = "too short a run to relocalise";
    }
  }
  if (refinement) *refinement = std::move(r);
  return map;
}

}  // namespace parkmap
