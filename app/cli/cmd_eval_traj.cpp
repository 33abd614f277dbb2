// parkmap eval-traj TRAJ.csv REFERENCE [--max-dt S] [--json]
// A trajectory against a reference path (core/mapping/trajectory_ate.h): REFERENCE is a
// trajectory CSV (trajectory.csv's format) or a log whose records carry reference poses (a
// CARMEN log: each laser record's corrected pose). Pairs are matched by time (nearest estimate
// within --max-dt, default 0.05 s); prints `ate_m=... max_m=... pairs=...` after the best rigid
// fit. A malformed line of a CSV is bad input (exit 2, file and line named); so is a reference
// without poses or no pair at all.
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/diagnostic.h"
#include "core/io/log_open.h"
#include "core/io/trajectory_csv.h"
#include "core/mapping/trajectory_ate.h"

namespace parkmap::cli {
namespace {

bool is_trajectory_csv(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  if (!in || !std::getline(in, first)) return false;
  if (!first.empty() && first.back() == '\r') first.pop_back();
  return first == kTrajectoryCsvHeader;
}

// Every malformed line is an error here: a silently shorter path would score better.
Trajectory load_csv_strict(const std::string& path) {
  ReadStats stats;
  Trajectory t = load_trajectory_csv(path, &stats);
  if (stats.skipped > 0) throw InputError(stats.diagnostics.front());
  return t;
}

Trajectory load_reference(const std::string& path, std::ostream& err) {
  if (is_trajectory_csv(path)) return load_csv_strict(path);
  auto source = open_log(path);
  Trajectory t;
  while (auto r = source->next()) {
    if (r->reference) t.push_back({r->scan.t_s, *r->reference});
  }
  if (source->stats().skipped > 0) {
    err << "parkmap eval-traj: skipped " << source->stats().skipped
        << " malformed record(s), first: " << source->stats().diagnostics.front().to_string()
        << "\n";
  }
  if (t.empty()) throw InputError(path + ": no reference poses (not a trajectory CSV either)");
  return t;
}

}  // namespace

int cmd_eval_traj(const Argv& argv, std::ostream& out, std::ostream& err) {
  const Args args(argv, {"max-dt"}, {"json"});
  if (args.positionals().size() != 2) throw UsageError("expected TRAJ.csv and REFERENCE");
  const double max_dt_s = args.number("max-dt", 0.05);
  if (!(max_dt_s >= 0.0)) throw UsageError("--max-dt: expected a number >= 0");
  const std::string& traj_path = args.positionals()[0];
  const Trajectory estimate = load_csv_strict(traj_path);
  const Trajectory reference = load_reference(args.positionals()[1], err);
  const TrajectoryAte ate = trajectory_ate(match_by_time(estimate, reference, max_dt_s));
  if (ate.pairs == 0) {
    throw InputError(traj_path + ": no pose within " + std::to_string(max_dt_s) +
                     " s of a reference pose");
  }
  if (args.flag("json")) {
    const nlohmann::json j = {
        {"ate_m", ate.ate_m},
        {"max_m", ate.max_m},
        {"mean_m", ate.mean_m},
        {"heading_rmse_rad", ate.heading_rmse_rad},
        {"pairs", ate.pairs},
        {"transform",
         {{"x_m", ate.transform.x}, {"y_m", ate.transform.y}, {"theta_rad", ate.transform.theta}}}};
    out << j.dump(2) << "\n";
    return kExitOk;
  }
  char line[200];
  std::snprintf(line, sizeof line, "ate_m=%.4f max_m=%.4f pairs=%d heading_rmse_deg=%.3f\n",
                ate.ate_m, ate.max_m, ate.pairs, ate.heading_rmse_rad * 180.0 / 3.14159265358979);
  out << line;
  return kExitOk;
}

}  // namespace parkmap::cli
