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
#include "app/cli/saved_map_args.h"
#include "app/cli/serial_args.h"
#include "app/cli/serial_source.h"
#include "app/cli/stop_signal.h"
#include "core/grid/grid_builder.h"
#include "core/io/atomic_file.h"
#include "core/io/grid_files.h"
#include "core/io/log_open.h"
#include "core/io/loop_closures_csv.h"
#include "core/io/map_json.h"
#include "core/io/params_json.h"
#include "core/io/structure_csv.h"
#include "core/io/trajectory_csv.h"
#include "core/pipeline/motion_source.h"
#include "core/pipeline/pipeline.h"
#include "core/pipeline/run_stats.h"
#include "core/revisit/structure_points.h"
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

// grid.png + grid.yaml along the final trajectory from `log` read again (every scan's
// returns), or in a live session from the refinement steps' kept surfaces; the grid's figures
// go to `stats`. A live session whose steps kept none (loop.enabled or
// mapping.refine_scan_links off) gets no grid, said on `err`.
void write_grid(const fs::path& dir, const Pipeline& pipeline, const VehicleMap& map,
                const std::optional<std::string>& log, nlohmann::json& stats, std::ostream& err) {
  const auto t0 = Clock::now();
  const GridOptions& options = pipeline.params().grid;
  std::optional<GridMap> grid;
  int64_t scans = 0;
  if (log) {
    auto source = open_log(*log);
    GridFromLog g = grid_from_log(*source, map.trajectory, map.vehicles, options);
    scans = g.scans_cast;
    grid = std::move(g.grid);
  } else {
    const RefinementSteps& steps = pipeline.refinement_steps();
    grid = grid_from_steps(steps, map.trajectory, map.vehicles, options);
    scans = std::count_if(steps.begin(), steps.end(), [](const auto& s) { return s->scan_points; });
  }
  if (!grid) {
    err << "parkmap run: no occupancy grid: the steps kept no scan points (loop.enabled or "
           "mapping.refine_scan_links is off)\n";
    return;
  }
  save_grid_files((dir / "grid.yaml").string(), *grid);
  stats["grid"] = {{"cols", grid->cols()},
                   {"rows", grid->rows()},
                   {"resolution_m", grid->resolution_m},
                   {"occupied_cells", grid->count(GridMap::kOccupied)},
                   {"free_cells", grid->count(GridMap::kFree)},
                   {"from", log ? "log" : "steps"},
                   {"scans_cast", scans},
                   {"ms", std::chrono::duration<double, std::milli>(Clock::now() - t0).count()}};
}

// Returns the number of map landmarks (vehicles or trees).
size_t write_outputs(const fs::path& dir, const Pipeline& pipeline, const std::string& name,
                     const RunStats& stats, double wall_s, const ReadStats& read,
                     const std::optional<std::string>& log, std::ostream& err) {
  MapRefinement refinement;
  const VehicleMap map = pipeline.build_map(name, &refinement);
  if (refinement.saved_map && !refinement.saved_map->transform) {
    const Relocalisation& r = refinement.saved_map->relocalisation;
    char scores[160];
    std::snprintf(scores, sizeof scores, " (best match score %.2f; another place %.2f)", r.score,
                  r.alternative_score);
    throw InputError("--map: the start was not found in the saved map: " + r.refused + scores +
                     "; nothing written. Give it with --initial-pose X,Y,THETA");
  }
  save_map_file((dir / "map.json").string(), map);
  save_trajectory_csv((dir / "trajectory.csv").string(), map.trajectory);
  if (refinement.steps > 0)
    save_loop_closures_csv((dir / "closures.csv").string(), refinement.closures, map.trajectory);
  save_trajectory_csv((dir / "trajectory_best.csv").string(),
                      pipeline.best_trajectory().to_trajectory());
  if (!pipeline.odometry_trajectory().empty()) {
    save_trajectory_csv((dir / "trajectory_odom.csv").string(),
                        pipeline.odometry_trajectory().to_trajectory());
  }
  nlohmann::json j = stats.to_json(wall_s, static_cast<int64_t>(map.vehicles.size()));
  if (!map.trees.empty()) j["map_trees"] = map.trees.size();
  j["source"] = {{"log", name}, {"records", read.records}, {"skipped", read.skipped}};
  j["seed"] = pipeline.params().slam.seed;
  if (refinement.steps > 0) {
    j["refinement"] = {
        {"steps", refinement.steps},
        {"observations", refinement.observations},
        {"associated", refinement.associated},
        {"iterations", refinement.iterations},
        {"cost_before", refinement.cost_before},
        {"cost_after", refinement.cost_after},
        {"started_from_odometry", refinement.started_from_odometry},
        {"scan_links", refinement.scan_links},
        {"cost_from_filter", refinement.cost_from_filter},
        {"cost_from_odometry", refinement.cost_from_odometry},
        {"odometry_scale_error", refinement.odometry_scale_error},
        {"odometry_rotation_scale_error", refinement.odometry_rotation_scale_error},
        {"odometry_heading_drift_rad_per_m", refinement.odometry_heading_drift_rad_per_m},
        {"link_noise_scale", refinement.link_noise_scale},
        {"ms", refinement.elapsed_ms},
        {"audit", {{"vehicles", refinement.audited}, {"dropped", refinement.audit_dropped}}},
        {"duplicates_merged", refinement.duplicates_merged}};
    if (const auto& saved = refinement.saved_map; saved && saved->transform) {
      const Pose2& t = *saved->transform;
      const MapLocalisation& l = saved->localisation;
      j["saved_map"] = {{"steps", l.steps},
                        {"localised", l.priors.size()},
                        {"gated", l.gated},
                        {"mean_score", l.mean_score},
                        {"transform", {t.x, t.y, t.theta}},
                        {"relocalised", saved->relocalised}};
      if (saved->relocalised) {
        j["saved_map"]["relocalise_score"] = saved->relocalisation.score;
        j["saved_map"]["alternative_score"] = saved->relocalisation.alternative_score;
      }
    }
    const LoopClosureSearch& l = refinement.loops;
    nlohmann::json rejected = nlohmann::json::object();
    for (const char* reason : LoopClosureSearch::kReasons) rejected[reason] = l.refused_for(reason);
    const auto long_links = std::count_if(refinement.closures.begin(), refinement.closures.end(),
                                          [](const LoopClosure& c) { return c.long_link; });
    j["loop_closure"] = {{"candidates", l.candidates},
                         {"accepted", refinement.closures.size()},
                         {"long_links", long_links},
                         {"rejected", rejected},
                         {"search_ms", l.ms}};
  }
  if (pipeline.params().grid.enabled) write_grid(dir, pipeline, map, log, j, err);
  // What a later visit localises against (run --map): the steps' returns along the final path.
  const std::vector<Eigen::Vector2d> structure =
      structure_points(pipeline.refinement_steps(), map.trajectory);
  if (!structure.empty()) {
    save_structure_csv((dir / "structure.csv").string(), structure);
    j["structure_points"] = structure.size();
  }
  write_file_atomically((dir / "stats.json").string(),
                        [&](std::ostream& out) { out << j.dump(2) << "\n"; });
  return map.vehicles.size() + map.trees.size();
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
      write_outputs(dir, pipeline, source->name(), stats, wall_s, source->stats(), log, err);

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
