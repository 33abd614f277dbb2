// parkmap eval-detect LOG TRUTH [--every N] [--params FILE] [--json] [--errors]
//                   [--max-hit-spacing M] [--context]
// Runs vehicle detection (paper section 3) on every N-th scan of LOG and scores it against the
// simulator's truth.json (core/detection/detection_eval.h, issue 3's definitions): per stage,
// the precision of the hypotheses (stage 1: every histogram peak; stage 2: the accepted ones),
// the recall of the truth vehicles seen in each scan (0.5 m of two adjacent sides hit) and the
// mean centre and axis errors of the matches (centre within 0.4 m, axis within 8 deg mod 180).
// on_vehicle counts the unmatched hypotheses lying on a truth vehicle (half their box in it: a
// vehicle placed or sized off), precision_not_structure counts them as right.
// --errors also lists, per scan, the seen vehicles stage 2 missed and its false acceptances
// (their size, whether it was measured, and the offset from the nearest truth vehicle).
// --max-hit-spacing changes what "hit" means for a side (default 0.3 m: neighbouring hits
// farther apart leave the stretch between them unobserved; a large value counts the extent).
// --context scores stage 2 after the structure checks on recent scans (inside_seen.h: points
// inside, side continuation and attached surfaces in the accumulated points), placed by the
// log's odometry as `parkmap run` places them: the detections the pipeline passes on.
// It also checks the SLAM observation model (core/pipeline/observation_noise.h): the rms errors
// of the matched stage-2 observations by kind of view, next to the stds the filter gives them
// with the --params in force, to calibrate slam.obs_sigma_* on a log with truth.
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/detection/detection_eval.h"
#include "core/detection/vehicle_detector.h"
#include "core/io/log_open.h"
#include "core/io/params_json.h"
#include "core/io/scan_points_export.h"
#include "core/pipeline/observation_noise.h"
#include "core/pipeline/structure_context.h"
#include "core/sim/truth.h"

namespace parkmap::cli {
namespace {

std::string num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string pose_text(const Pose2& p) {
  return "(" + num(p.x, 2) + ", " + num(p.y, 2) + ", " + num(rad2deg(p.theta), 1) + " deg)";
}

// The hypothesis whose box centre is nearest `at` (-1 when there is none).
int nearest_hypothesis(const Detection& d, const Pose2& at) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < d.hypotheses.size(); ++i) {
    const double dist = (d.hypotheses[i].box.pose.translation() - at.translation()).norm();
    if (dist < best_d) best_d = dist, best = static_cast<int>(i);
  }
  return best;
}

int nearest_vehicle(const std::vector<OrientedBox>& vehicles, const Pose2& at) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < vehicles.size(); ++i) {
    const double dist = (vehicles[i].pose.translation() - at.translation()).norm();
    if (dist < best_d) best_d = dist, best = static_cast<int>(i);
  }
  return best;
}

// One line per stage-2 error of one scan (sensor frame poses).
void print_errors(int64_t index, const Detection& d, const std::vector<OrientedBox>& vehicles,
                  const DetectionErrors& e, std::ostream& out) {
  const std::string head = "scan " + std::to_string(index) + " t_s=" + num(d.t_s, 3) + ": ";
  for (int v : e.missed) {
    const OrientedBox& b = vehicles[static_cast<size_t>(v)];
    out << head << "missed vehicle " << v << " " << pose_text(b.pose) << " " << num(b.length_m, 2)
        << "x" << num(b.width_m, 2) << " m";
    const int h = nearest_hypothesis(d, b.pose);
    if (h >= 0) {
      const VehicleHypothesis& n = d.hypotheses[static_cast<size_t>(h)];
      out << "; nearest hypothesis " << pose_text(n.box.pose) << " support=" << num(n.support, 3)
          << " " << to_string(n.reason);
    }
    out << "\n";
  }
  for (int h : e.false_accepted) {
    const VehicleHypothesis& n = d.hypotheses[static_cast<size_t>(h)];
    out << head << "false vehicle " << pose_text(n.box.pose) << " " << num(n.box.length_m, 2) << "x"
        << num(n.box.width_m, 2) << " m support=" << num(n.support, 3)
        << " length_to_end=" << n.length_to_end << " width_to_end=" << n.width_to_end
        << " recent_length=" << n.recent_length;
    const int v = nearest_vehicle(vehicles, n.box.pose);
    if (v >= 0) {
      // The offset in the truth vehicle's frame tells a box placed off along it (a length not
      // seen) from one beside it.
      const OrientedBox& t = vehicles[static_cast<size_t>(v)];
      const Eigen::Vector2d off = t.pose.inverse_transform(n.box.pose.translation());
      out << "; nearest truth vehicle " << v << " " << pose_text(t.pose) << " "
          << num(t.length_m, 2) << "x" << num(t.width_m, 2) << " m, off along " << num(off.x(), 2)
          << " across " << num(off.y(), 2) << " m";
    }
    out << "\n";
  }
}

nlohmann::json stage_json(const StageStats& s) {
  return {{"precision", s.precision()},
          {"recall", s.recall()},
          {"centre_err_m", s.mean_centre_err_m()},
          {"axis_err_deg", rad2deg(s.mean_axis_err_rad())},
          {"hypotheses", s.hypotheses},
          {"matched", s.matched},
          {"seen", s.seen},
          {"seen_matched", s.seen_matched},
          {"on_vehicle", s.on_vehicle},
          {"precision_not_structure", s.precision_not_structure()}};
}

nlohmann::json noise_json(const ObservationNoise& noise) {
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < kNoiseKinds; ++i) {
    const auto k = static_cast<NoiseKind>(i);
    const NoiseGroup& g = noise[k];
    j[to_string(k)] = {{"n", g.n},
                       {"rms", g.rms_error()},
                       {"model_std", g.model_rms_std()},
                       {"unit", is_angle(k) ? "rad" : "m"},
                       {"parameter", model_parameter(k)}};
  }
  return j;
}

void print_noise(const ObservationNoise& noise, std::ostream& out) {
  out << "observation noise of the matched stage-2 observations (rms) and the SLAM model's std:\n";
  for (int i = 0; i < kNoiseKinds; ++i) {
    const auto k = static_cast<NoiseKind>(i);
    const NoiseGroup& g = noise[k];
    const bool deg = is_angle(k);  // angles in degrees, lengths in metres
    const double f = deg ? rad2deg(1.0) : 1.0;
    const char* unit = deg ? " deg" : " m";
    out << "noise " << to_string(k) << " n=" << g.n << " rms=" << num(f * g.rms_error(), 3) << unit
        << " model=" << num(f * g.model_rms_std(), 3) << unit << " (" << model_parameter(k)
        << ")\n";
  }
}

void print_stage(const char* name, const StageStats& s, std::ostream& out) {
  out << name << " precision=" << num(s.precision(), 3) << " recall=" << num(s.recall(), 3)
      << " centre_err_m=" << num(s.mean_centre_err_m(), 3)
      << " axis_err_deg=" << num(rad2deg(s.mean_axis_err_rad()), 2)
      << " hypotheses=" << s.hypotheses << " matched=" << s.matched << " seen=" << s.seen
      << " seen_matched=" << s.seen_matched << " on_vehicle=" << s.on_vehicle
      << " precision_not_structure=" << num(s.precision_not_structure(), 3) << "\n";
}

}  // namespace

int cmd_eval_detect(const Argv& argv, std::ostream& out, std::ostream& err) {
  const Args args(argv, {"every", "params", "max-hit-spacing"}, {"json", "errors", "context"});
  if (args.positionals().size() != 2) throw UsageError("expected LOG and TRUTH");
  const long every = args.integer("every", 1);
  if (every < 1) throw UsageError("--every: expected a positive integer");
  const Params params = args.value("params") ? load_params_file(*args.value("params")) : Params{};
  const std::string& log = args.positionals()[0];
  const std::string& truth_file = args.positionals()[1];
  const Truth truth = load_truth_file(truth_file);
  if (truth.trajectory.empty()) {
    throw InputError(truth_file + ": the truth has no trajectory: cannot place its vehicles");
  }

  auto source = open_log(log);
  VehicleDetector detector(params.vehicle, params.segmentation, params.histogram, params.gating,
                           params.structure);
  DetectionMatchOptions match;
  match.max_hit_spacing_m = args.number("max-hit-spacing", match.max_hit_spacing_m);
  if (!(match.max_hit_spacing_m > 0.0)) throw UsageError("--max-hit-spacing: expected metres > 0");
  DetectionEval eval;
  ObservationNoise noise;
  // --context: the recent scans as the pipeline keeps them (Pipeline::run_step): placed by the
  // odometry corrected by their own scan matching, cleared where the odometry breaks.
  const bool context = args.flag("context");
  StructureContext recent(params.structure, params.scanmatch);
  std::optional<Pose2> previous_odometry;
  int64_t index = 0;
  for (; auto r = source->next(); ++index) {
    if (index % every != 0) continue;
    const std::optional<Pose2> robot = pose_at(truth.trajectory, r->scan.t_s);
    if (!robot) {
      throw InputError(truth_file + ": no truth pose near t_s=" + num(r->scan.t_s, 3) + " (scan " +
                       std::to_string(index) + " of " + source->name() + ")");
    }
    Detection d = detector.detect(r->scan);
    if (context) {
      const std::optional<Pose2> motion =
          r->odometry && previous_odometry ? std::optional<Pose2>(r->odometry->pose) : std::nullopt;
      if (!motion) recent.clear();
      if (motion) {
        const Pose2 sensor = recent.placed(*motion) * r->scan.sensor_in_robot;
        if (recent.applies_to(d)) recent.check(d, sensor, params.gating);
        recent.remember(d, sensor, params.gating.inner_ratio * params.vehicle.length_m);
        recent.add(r->scan, *motion);
      }
      previous_odometry = r->odometry ? std::optional<Pose2>(r->odometry->pose) : std::nullopt;
    }
    const auto vehicles = vehicles_in_sensor_frame(truth.vehicles, *robot, r->scan.sensor_in_robot);
    DetectionErrors errors;
    accumulate_detection(r->scan, d, vehicles, match, eval, &errors);
    for (const auto& [h, v] : errors.matched) {
      add_observation_error(d.hypotheses[static_cast<size_t>(h)], vehicles[static_cast<size_t>(v)],
                            params.slam, params.vehicle, noise);
    }
    if (args.flag("errors")) print_errors(index, d, vehicles, errors, out);
  }
  if (eval.scans == 0) throw InputError(source->name() + ": no scans to evaluate");
  if (source->stats().skipped > 0) {
    err << "parkmap eval-detect: skipped " << source->stats().skipped
        << " malformed record(s), first: " << source->stats().diagnostics.front().to_string()
        << "\n";
  }

  if (args.flag("json")) {
    const nlohmann::json j = {{"log", source->name()},
                              {"scans", eval.scans},
                              {"every", every},
                              {"max_hit_spacing_m", match.max_hit_spacing_m},
                              {"context", context},
                              {"truth_vehicles", truth.vehicles.size()},
                              {"stage1", stage_json(eval.stage1)},
                              {"stage2", stage_json(eval.stage2)},
                              {"observation_noise", noise_json(noise)}};
    out << j.dump(2) << "\n";
    return kExitOk;
  }
  out << "eval-detect: " << eval.scans << " scans of " << index << " (every " << every << "), "
      << truth.vehicles.size() << " truth vehicles\n";
  print_stage("stage1", eval.stage1, out);
  print_stage("stage2", eval.stage2, out);
  print_noise(noise, out);
  return kExitOk;
}

}  // namespace parkmap::cli
