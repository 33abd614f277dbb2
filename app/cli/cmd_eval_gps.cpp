// parkmap eval-gps OUTDIR GPS [--antenna X,Y] [--max-gap S] [--json]
// Scores a `parkmap run` output folder against GPS fixes (core/mapping/gps_eval.h): each fix is
// matched in time to OUTDIR/trajectory.csv (and trajectory_best.csv, trajectory_odom.csv when
// present), each trajectory gets its own best rigid transform onto the GPS frame (least
// squares, no scale), and the RMSE, median and maximum distances are printed, the SLAM
// estimate next to dead reckoning. GPS is Victoria Park's GPS.txt, its folder or its zip.
// --antenna: where the position is read on the robot (robot frame, m; default 0,0, the
// odometry's reference point). --max-gap: fixes between two poses farther apart in time than
// this are skipped (default 1 s).
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/gps.h"
#include "core/io/trajectory_csv.h"
#include "core/mapping/gps_eval.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

std::optional<GpsErrors> errors_of(const fs::path& file, const std::vector<GpsFix>& fixes,
                                   double max_gap_s, const Eigen::Vector2d& antenna,
                                   std::ostream& err) {
  if (!fs::exists(file)) return std::nullopt;
  ReadStats stats;
  const Trajectory t = load_trajectory_csv(file.string(), &stats);
  if (stats.skipped > 0) {
    err << "parkmap eval-gps: skipped " << stats.skipped
        << " malformed line(s), first: " << stats.diagnostics.front().to_string() << "\n";
  }
  return gps_errors(match_gps(t, fixes, max_gap_s, antenna));
}

Eigen::Vector2d parse_antenna(const std::optional<std::string>& v) {
  if (!v) return Eigen::Vector2d::Zero();
  double x = 0.0, y = 0.0;
  char tail = 0;
  if (std::sscanf(v->c_str(), "%lf,%lf%c", &x, &y, &tail) != 2) {
    throw UsageError("--antenna: expected X,Y in metres, got '" + *v + "'");
  }
  return {x, y};
}

std::string line_of(const char* name, const GpsErrors& e) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s pairs=%d rmse_m=%.3f median_m=%.3f max_m=%.3f", name, e.pairs,
                e.rmse_m, e.median_m, e.max_m);
  return buf;
}

nlohmann::json json_of(const std::optional<GpsErrors>& e) {
  if (!e) return nullptr;
  return {{"pairs", e->pairs},
          {"rmse_m", e->rmse_m},
          {"median_m", e->median_m},
          {"max_m", e->max_m},
          {"transform",
           {{"x_m", e->transform.x}, {"y_m", e->transform.y}, {"theta_rad", e->transform.theta}}}};
}

}  // namespace

int cmd_eval_gps(const Argv& argv, std::ostream& out, std::ostream& err) {
  const Args args(argv, {"antenna", "max-gap"}, {"json"});
  if (args.positionals().size() != 2) throw UsageError("expected OUTDIR and GPS");
  const fs::path dir = args.positionals()[0];
  const double max_gap_s = args.number("max-gap", 1.0);
  if (!(max_gap_s > 0.0)) throw UsageError("--max-gap: expected a positive number of seconds");
  const Eigen::Vector2d antenna = parse_antenna(args.value("antenna"));
  ReadStats gps_stats;
  const std::vector<GpsFix> fixes = read_victoria_gps(args.positionals()[1], &gps_stats);
  if (gps_stats.skipped > 0) {
    err << "parkmap eval-gps: skipped " << gps_stats.skipped
        << " malformed GPS row(s), first: " << gps_stats.diagnostics.front().to_string() << "\n";
  }
  const auto mean = errors_of(dir / "trajectory.csv", fixes, max_gap_s, antenna, err);
  if (!mean) throw IoError("cannot open " + (dir / "trajectory.csv").string());
  if (mean->pairs < 2) {
    throw InputError(args.positionals()[1] + ": fewer than 2 GPS fixes fall within " +
                     (dir / "trajectory.csv").string() + "'s time span");
  }
  const auto best = errors_of(dir / "trajectory_best.csv", fixes, max_gap_s, antenna, err);
  const auto odom = errors_of(dir / "trajectory_odom.csv", fixes, max_gap_s, antenna, err);

  if (args.flag("json")) {
    nlohmann::json j = {{"fixes", fixes.size()},
                        {"trajectory", json_of(mean)},
                        {"trajectory_best", json_of(best)},
                        {"odometry", json_of(odom)}};
    if (odom && mean->rmse_m > 0.0) j["improvement"] = odom->rmse_m / mean->rmse_m;
    out << j.dump(2) << "\n";
    return kExitOk;
  }
  out << line_of("trajectory", *mean) << "\n";
  if (best) out << line_of("trajectory_best", *best) << "\n";
  if (odom) {
    out << line_of("odometry", *odom);
    if (mean->rmse_m > 0.0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " improvement=%.1fx", odom->rmse_m / mean->rmse_m);
      out << buf;
    }
    out << "\n";
  }
  return kExitOk;
}

}  // namespace parkmap::cli
