// parkmap eval OUTDIR TRUTH [--log LOG] [--json]
// Scores a `parkmap run` output folder against the simulator's truth.json (core/mapping/
// map_eval.h): map precision and recall (centre within 0.5 m, axis within 10 deg modulo 180),
// vehicle centre RMSE and axis RMSE, and the trajectories' absolute error against the truth
// next to the raw odometry's. With --log (the log that was run), recall counts only the truth
// vehicles seen from two sides in at least two scans; without it, every truth vehicle.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/log_open.h"
#include "core/io/map_json.h"
#include "core/io/trajectory_csv.h"
#include "core/mapping/map_eval.h"
#include "core/mapping/size_eval.h"
#include "core/sim/truth.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

// The truth pose at time t (nearest earlier pose, interpolated to the next one).
Pose2 truth_at(const Trajectory& truth, double t_s, size_t& j) {
  while (j + 1 < truth.size() && truth[j + 1].t_s <= t_s) ++j;
  if (j + 1 >= truth.size() || t_s <= truth[j].t_s) return truth[j].pose;
  const double a = (t_s - truth[j].t_s) / (truth[j + 1].t_s - truth[j].t_s);
  const Pose2& p = truth[j].pose;
  const Pose2& q = truth[j + 1].pose;
  return {p.x + a * (q.x - p.x), p.y + a * (q.y - p.y), p.theta + a * angle_diff(q.theta, p.theta)};
}

std::vector<bool> seen_in_log(const std::string& log, const Truth& truth, int min_scans) {
  std::vector<int> seen(truth.vehicles.size(), 0);
  if (truth.trajectory.empty())
    throw InputError("truth has no trajectory: cannot tell what " + log + " saw");
  auto source = open_log(log);
  size_t j = 0;
  while (auto r = source->next()) {
    count_seen(r->scan, truth_at(truth.trajectory, r->scan.t_s, j), truth.vehicles, seen);
  }
  std::vector<bool> considered;
  for (int s : seen) considered.push_back(s >= min_scans);
  return considered;
}

std::optional<TrajectoryEval> trajectory_eval(const fs::path& file, const Truth& truth,
                                              std::ostream& err) {
  if (!fs::exists(file)) return std::nullopt;
  ReadStats stats;
  const Trajectory t = load_trajectory_csv(file.string(), &stats);
  if (stats.skipped > 0) {
    err << "parkmap eval: skipped " << stats.skipped
        << " malformed line(s), first: " << stats.diagnostics.front().to_string() << "\n";
  }
  return evaluate_trajectory(t, truth.trajectory);
}

std::string num(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

int cmd_eval(const Argv& argv, std::ostream& out, std::ostream& err) {
  const Args args(argv, {"log"}, {"json"});
  if (args.positionals().size() != 2) throw UsageError("expected OUTDIR and TRUTH");
  const fs::path dir = args.positionals()[0];
  const Truth truth = load_truth_file(args.positionals()[1]);
  const VehicleMap map = load_map_file((dir / "map.json").string());
  const MapEvalOptions options;
  std::vector<bool> considered;
  if (auto log = args.value("log")) considered = seen_in_log(*log, truth, options.min_seen_scans);
  const MapEval m = evaluate_map(map.vehicles, truth.vehicles, considered, options);
  const auto mean = trajectory_eval(dir / "trajectory.csv", truth, err);
  const auto best = trajectory_eval(dir / "trajectory_best.csv", truth, err);
  const auto odom = trajectory_eval(dir / "trajectory_odom.csv", truth, err);
  if (!mean) throw IoError("cannot open " + (dir / "trajectory.csv").string());
  const SizeEval size = evaluate_sizes(map.vehicles, truth, m.pairs);

  if (args.flag("json")) {
    auto traj = [](const std::optional<TrajectoryEval>& t) -> nlohmann::json {
      if (!t) return nullptr;
      return {{"poses", t->poses},
              {"rmse_m", t->rmse_m},
              {"max_m", t->max_m},
              {"heading_rmse_rad", t->heading_rmse_rad}};
    };
    const nlohmann::json j = {
        {"map",
         {{"precision", m.precision()},
          {"recall", m.recall()},
          {"centre_rmse_m", m.centre_rmse_m},
          {"axis_rmse_deg", rad2deg(m.axis_rmse_rad)},
          {"vehicles", m.map_vehicles},
          {"matched", m.matched},
          {"truth", m.truth_vehicles},
          {"considered", m.truth_considered},
          {"recall_of",
           args.value("log") ? "seen from two sides in >= 2 scans" : "all truth vehicles"}}},
        {"size",
         {{"matched", size.matched},
          {"length_measured", size.length_measured},
          {"length_rmse_m", size.length_rmse_m},
          {"width_measured", size.width_measured},
          {"width_rmse_m", size.width_rmse_m},
          {"vans", size.vans},
          {"vans_measured", size.vans_measured},
          {"van_length_rmse_m", size.van_length_rmse_m},
          {"class_accuracy", size.class_accuracy()},
          {"class_unknown", size.class_unknown},
          {"van_class_accuracy", size.van_accuracy()}}},
        {"trajectory", traj(mean)},
        {"trajectory_best", traj(best)},
        {"odometry", traj(odom)}};
    out << j.dump(2) << "\n";
    return kExitOk;
  }
  out << "map precision=" << num(m.precision(), 3) << " recall=" << num(m.recall(), 3)
      << " centre_rmse_m=" << num(m.centre_rmse_m, 3)
      << " axis_err_deg=" << num(rad2deg(m.axis_rmse_rad), 2) << " vehicles=" << m.map_vehicles
      << " matched=" << m.matched << " truth=" << m.truth_vehicles
      << " considered=" << m.truth_considered
      << (args.value("log") ? "" : " (all; --log LOG: seen only)") << "\n";
  out << "trajectory rmse_m=" << num(mean->rmse_m, 3) << " max_m=" << num(mean->max_m, 3);
  if (best) out << " best_rmse_m=" << num(best->rmse_m, 3);
  if (odom) {
    out << " odometry_rmse_m=" << num(odom->rmse_m, 3) << " odometry_max_m=" << num(odom->max_m, 3);
    if (mean->rmse_m > 0.0) out << " improvement=" << num(odom->rmse_m / mean->rmse_m, 1) << "x";
  }
  out << "\n";
  out << "size length_rmse_m=" << num(size.length_rmse_m, 3) << " (measured "
      << size.length_measured << " of " << size.matched
      << ") width_rmse_m=" << num(size.width_rmse_m, 3) << " (measured " << size.width_measured
      << ") van_length_rmse_m=" << num(size.van_length_rmse_m, 3) << " (measured "
      << size.vans_measured << " of " << size.vans
      << " vans) class_accuracy=" << num(size.class_accuracy(), 3)
      << " unknown=" << size.class_unknown << " van_class_accuracy=" << num(size.van_accuracy(), 3)
      << "\n";
  return kExitOk;
}

}  // namespace parkmap::cli
