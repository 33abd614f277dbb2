// parkmap run LOG | --port P [--params FILE] [--particles N] [--seed S]
//            [--landmarks vehicles|trees] [--motion odometry|scan_matching|fused|auto]
//            [--ignore-odometry] [--max-scans K] --out DIR
// --ignore-odometry runs as if the source had no odometry (laser only: scan matching drives
// the filter unless slam.motion is odometry, then the random walk); --motion sets slam.motion.
// --odometry-from-reference SCALE,BIAS,NOISE replaces the odometry by one made from the log's
// reference poses (CARMEN corrected poses) with the simulator's odometry model (core/sim/
// odometry_model.h): distance and turn scale error SCALE, heading bias BIAS rad/m, random
// errors NOISE per sqrt(m) (and per sqrt(rad)); 0,0,0 is the reference motion exactly. For the
// laser odometry study (scripts/study-laser-odometry).
// Runs the whole pipeline (detection, FastSLAM, map construction; core/pipeline/pipeline.h)
// over a log or a live scanner and writes DIR/map.json, trajectory.csv (weighted mean),
// trajectory_best.csv (best particle), trajectory_odom.csv (dead reckoning, when the log has
// odometry), closures.csv (the loop closures of the refined path, when refined), grid.png +
// grid.yaml (the occupancy grid of the static structure along trajectory.csv, unless
// grid.enabled is off; core/grid/grid_builder.h) and stats.json. A
// progress bar goes to stderr when it is a terminal. The same input, params and seed give the same
// map and trajectories.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "app/cli/run_outputs.h"
#include "app/cli/saved_map_args.h"
#include "app/cli/serial_args.h"
#include "app/cli/serial_source.h"
#include "app/cli/stop_signal.h"
#include "core/io/log_open.h"
#include "core/io/params_json.h"
#include "core/pipeline/motion_source.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/run_stats.h"
#include "core/sim/odometry_model.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int64_t count_scans(const std::string& log) {
  auto source = open_log(log);
  int64_t n = 0;
  while (source->next()) ++n;
  return n;
}

// The landmark kind: --landmarks, else params' pipeline.landmarks, else (-1) what the source
// suggests (Victoria Park: trees).
void resolve_landmarks(const Args& args, const ScanSource& source, Params& params) {
  const auto v = args.value("landmarks");
  if (v && *v != "vehicles" && *v != "trees") {
    throw UsageError("--landmarks: expected vehicles or trees, got '" + *v + "'");
  }
  if (v) {
    params.pipeline.landmarks = *v == "trees" ? 1 : 0;
  } else if (params.pipeline.landmarks < 0) {
    params.pipeline.landmarks = source.suggested_landmarks() == LandmarkKind::kTrees ? 1 : 0;
  }
}

// --odometry-from-reference SCALE,BIAS,NOISE as the simulator's odometry options.
SimOptions reference_odometry_options(const std::string& text) {
  double scale = 0.0, bias = 0.0, noise = 0.0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf%c", &scale, &bias, &noise, &extra) != 3 ||
      noise < 0.0) {
    throw UsageError("--odometry-from-reference: expected SCALE,BIAS,NOISE, got '" + text + "'");
  }
  SimOptions o;
  o.perfect_odometry();
  o.odom_scale_error = o.odom_rot_scale_error = scale;
  o.odom_yaw_bias_rad_per_m = bias;
  o.odom_trans_sigma_per_sqrt_m = noise;
  o.odom_lateral_sigma_per_sqrt_m = 0.3 * noise;
  o.odom_rot_sigma_per_sqrt_m = 0.2 * noise;
  o.odom_rot_sigma_per_sqrt_rad = noise;
  return o;
}

// Dead reckoning integrated from the reference poses' motion; none where a record has none.
class ReferenceOdometry {
 public:
  ReferenceOdometry(const SimOptions& o, uint64_t seed) : model_(o, SimRandom(seed)) {}
  std::optional<Odometry> next(const ScanRecord& r) {
    if (!r.reference) return std::nullopt;
    if (previous_) model_.step(*previous_, *r.reference);
    previous_ = r.reference;
    return Odometry{r.scan.t_s, model_.pose()};
  }

 private:
  OdometryModel model_;
  std::optional<Pose2> previous_;
};

}  // namespace

int cmd_run(const Argv& argv, std::ostream& out, std::ostream& err) {
  std::set<std::string> value_options = serial_value_options();
  value_options.insert({"port", "out", "params", "particles", "seed", "landmarks", "motion",
                        "max-scans", "duration", "odometry-from-reference", "map", "initial-pose"});
  const Args args(argv, value_options, {"ignore-odometry"});
  const auto port = args.value("port");
  if (port ? !args.positionals().empty() : args.positionals().size() != 1) {
    throw UsageError("expected exactly one LOG, or --port P");
  }
  const fs::path dir = args.required("out");
  Params params = args.value("params") ? load_params_file(*args.value("params")) : Params{};
  const long particles = args.integer("particles", params.slam.particles);
  if (particles < 1 || particles > 5000) throw UsageError("--particles: expected 1..5000");
  params.slam.particles = static_cast<int>(particles);
  const long seed = args.integer("seed", params.slam.seed);
  if (seed < 0 || seed > 2147483647L) throw UsageError("--seed: expected 0..2147483647");
  params.slam.seed = static_cast<int>(seed);
  const long max_scans = args.integer("max-scans", 0);
  if (max_scans < 0) throw UsageError("--max-scans: expected >= 0");
  const double duration_s = args.number("duration", 0.0);
  if (const auto motion = args.value("motion")) {
    const auto code = motion_code(*motion);
    if (!code) throw UsageError("--motion: expected odometry, scan_matching, fused or auto");
    params.slam.motion = *code;
  }
  const bool ignore_odometry = args.flag("ignore-odometry");
  std::optional<ReferenceOdometry> reference_odometry;
  if (const auto v = args.value("odometry-from-reference"))
    reference_odometry.emplace(reference_odometry_options(*v), static_cast<uint64_t>(seed));

  const auto saved_map = saved_map_from_args(args, params.scanmatch);
  if (saved_map && !params.mapping.refine_scan_links)
    throw UsageError("--map needs mapping.refine_scan_links (the steps' scans are matched)");

  StopSignalScope signals;
  std::unique_ptr<ScanSource> source;
  SerialScanSource* serial = nullptr;
  if (port) {
    SerialSourceOptions options = serial_options_from_args(args, *port);
    options.log = &err;
    options.should_stop = [&] {
      return stop_requested() ||
             (duration_s > 0.0 && serial && serial->streaming_s() >= duration_s);
    };
    auto s = open_serial_source(options);
    serial = s.get();
    source = std::move(s);
  } else {
    source = open_log(args.positionals()[0]);
  }
  resolve_landmarks(args, *source, params);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw IoError("cannot create output folder " + dir.string() + ": " + ec.message());
  }

  // A bar only for a person watching: stderr is the process's terminal.
  const bool tty = &err == &std::cerr && isatty(STDERR_FILENO);
  int64_t total = 0;
  if (tty && !port) total = count_scans(args.positionals()[0]);
  if (max_scans > 0 && (total == 0 || total > max_scans)) total = tty ? max_scans : 0;
  ProgressBar bar(tty ? &err : nullptr, total);

  Pipeline pipeline(params);
  if (saved_map) pipeline.localise_in(saved_map);
  RunStats stats;
  const auto start = Clock::now();
  while (!stop_requested() && (max_scans == 0 || pipeline.scans() < max_scans)) {
    std::optional<ScanRecord> r = source->next();
    if (!r) break;
    if (reference_odometry) r->odometry = reference_odometry->next(*r);
    if (ignore_odometry) r->odometry.reset();
    stats.add(*pipeline.step(r->scan, r->odometry));
    bar.update(pipeline.scans());
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  bar.update(pipeline.scans(), true);
  if (pipeline.scans() == 0) throw InputError(source->name() + ": no scans to run on");
  const std::optional<std::string> log =
      port ? std::nullopt : std::optional<std::string>(args.positionals()[0]);
  const size_t vehicles =
      write_run_outputs(dir, pipeline, source->name(), stats, wall_s, source->stats(), log, err);

  char line[256];
  std::snprintf(line, sizeof line, "run: %lld scans in %.2f s (%.0f scans/s), %zu map %s -> %s\n",
                static_cast<long long>(pipeline.scans()), wall_s,
                wall_s > 0.0 ? static_cast<double>(pipeline.scans()) / wall_s : 0.0, vehicles,
                params.pipeline.landmarks == 1 ? "trees" : "vehicles", dir.string().c_str());
  out << line;
  if (source->stats().skipped > 0) {
    err << "parkmap run: skipped " << source->stats().skipped
        << " malformed record(s), first: " << source->stats().diagnostics.front().to_string()
        << "\n";
  }
  return kExitOk;
}

}  // namespace parkmap::cli
