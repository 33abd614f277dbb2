#include <iostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/io/diagnostic.h"

namespace parkmap::cli {

namespace {

const char* const kTuneDetails =
    "Searches the options of a set for the highest objective on the logs with their truth\n"
    "(simulator truth.json files, one per LOG in order) by CMA-ES (app/tune), from --params\n"
    "(default: the defaults), in --budget trials (default 200, the start included).\n"
    "  --tune detection (default): the 12 detection options (histogram.peak_threshold,\n"
    "     gating.*, histogram.sigma_*, structure.side_continuation_m) scored on stage-2\n"
    "     detection per scan, as eval-detect counts it, pooled over the logs.\n"
    "  --tune slam: 10 filter and map options scored on the final map, as `eval --log`\n"
    "     counts it (recall over the vehicles seen from two sides in two scans); all: both.\n"
    "Objective: F1 = 2PR/(P+R) of precision P and recall R, less W x (floor - P) when P is\n"
    "below the precision floor (--precision-floor, default 0.97; --floor-penalty W, default 1);\n"
    "for slam and all also less 0.1 x the trajectory RMSE in metres (against the truth path).\n"
    "Each trial runs on --jobs threads (default: every core). --validate logs are scored at\n"
    "the start and at the best only, apart from the tuned ones (to show overfitting).\n"
    "Writes BEST.json (passes `params --check`), DIR/trials.csv (every trial: objective, F1,\n"
    "precision, recall and each option's value) and DIR/tune.png (objective by trial); DIR is\n"
    "--out, default BEST.json's folder. Ctrl-C ends the search and keeps the best so far.\n";

}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
      {"info", "info LOG [--json]              summary of a log", cmd_info},
      {"simulate",
       "simulate --preset NAME|--layout FILE [--seed S] --out LOG --truth TRUTH "
       "[--scans N|--duration S] [--resolution-deg 0.5|1] [--sim-options FILE] [--noiseless] "
       "[--perfect-odometry] [--write-layout FILE] [--revisit-of TRUTH1 [--churn F] [--churn-seed "
       "S]] "
       "| simulate --list-presets",
       cmd_simulate},
      {"detect",
       "detect LOG --scan K [--json] [--params F] | detect LOG --out DIR [--every N] [--params F]",
       cmd_detect},
      {"eval-detect",
       "eval-detect LOG TRUTH [--every N] [--params F] [--json] [--errors] "
       "[--max-hit-spacing M] [--context]  detection precision/recall per stage",
       cmd_eval_detect},
      {"run",
       "run LOG|--port P [--params F] [--particles N] [--seed S] [--landmarks vehicles|trees] "
       "[--motion odometry|scan_matching|fused|auto] [--ignore-odometry] "
       "[--odometry-from-reference SCALE,BIAS,NOISE] [--max-scans K] [--duration S] [--baud B] "
       "[--variant V] [--units cm|mm] "
       "[--odom-udp PORT] [--connect-tries N] [--map PREV/map.json [--initial-pose X,Y,THETA]] "
       "--out DIR",
       cmd_run},
      {"eval", "eval OUTDIR TRUTH [--log LOG] [--json]  map and trajectory accuracy", cmd_eval},
      {"eval-traj",
       "eval-traj TRAJ.csv REFERENCE [--max-dt S] [--json]  trajectory against a reference "
       "(CSV or CARMEN log)",
       cmd_eval_traj},
      {"eval-gps",
       "eval-gps OUTDIR GPS [--antenna X,Y] [--max-gap S] [--json]  trajectory against GPS fixes",
       cmd_eval_gps},
      {"export",
       "export MAP.json --out DIR [--formats json,csv,svg,png,geojson] [--origin "
       "LAT,LON,HEADING_DEG]"
       " [--png-px-per-m N] [--svg-px-per-m N] [--scan-points LOG] [--trajectory CSV]",
       cmd_export},
      {"inspect",
       "inspect OUTDIR --log LOG --contact-sheet SHEET.png [--tile-px N] [--columns N] "
       "[--radius-m R] [--scale-bar|--no-scale-bar]  one tile of scan points per map vehicle, for "
       "review",
       cmd_inspect},
      {"record",
       "record --port P [--baud B] [--variant V] [--units cm|mm] [--odom-udp PORT] "
       "[--connect-tries N] --out FILE [--duration S]",
       cmd_record},
      {"convert", "convert NATIVE --out LOG        native LMS recording -> CARMEN log",
       cmd_convert},
      {"params", "params --defaults | --table | --check FILE  default parameters, table, check",
       cmd_params},
      {"diff", "diff A/map.json B/map.json --out DIR [--json] [...]  what changed", cmd_diff},
      {"bays", "bays MAP.json [MAP2.json ...] --out DIR [--json]  rows, free bays", cmd_bays},
      {"tune",
       "tune LOG... --truth TRUTH... [--validate LOG:TRUTH ...] [--tune detection|slam|all] "
       "[--budget N] [--jobs J] [--params F] [--seed S] [--every N] [--precision-floor P] "
       "[--floor-penalty W] [--sigma S] [--out DIR] --params-out BEST.json  search options "
       "against truth",
       cmd_tune, kTuneDetails},
  };
  return all;
}

int not_implemented(const char* name, std::ostream& err) {
  err << "parkmap " << name << ": not implemented yet\n";
  return kExitUsage;
}

namespace {

void print_help(std::ostream& out) {
  out << "parkmap " << PARKMAP_VERSION
      << " - car park maps from a 2D laser scanner\n\nUsage: parkmap COMMAND [options]\n\n"
         "Commands:\n";
  for (const auto& c : commands()) out << "  " << c.synopsis << "\n";
  out << "\nEvery command takes --help. Exit codes: 0 ok, 1 usage error, 2 bad input, "
         "3 I/O or device failure.\n";
}

}  // namespace

int run_cli(const Argv& argv, std::ostream& out, std::ostream& err) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h" || argv[0] == "help") {
    print_help(argv.empty() ? err : out);
    return argv.empty() ? kExitUsage : kExitOk;
  }
  if (argv[0] == "--version") {
    out << "parkmap " << PARKMAP_VERSION << "\n";
    return kExitOk;
  }
  for (const auto& c : commands()) {
    if (argv[0] != c.name) continue;
    const Argv rest(argv.begin() + 1, argv.end());
    for (const auto& a : rest) {
      if (a == "--help" || a == "-h") {
        out << "Usage: parkmap " << c.synopsis << "\n";
        if (c.details) out << "\n" << c.details;
        return kExitOk;
      }
      if (a == "--version") {
        out << "parkmap " << PARKMAP_VERSION << "\n";
        return kExitOk;
      }
    }
    try {
      return c.run(rest, out, err);
    } catch (const UsageError& e) {
      err << "parkmap " << c.name << ": " << e.what() << "\nUsage: parkmap " << c.synopsis << "\n";
      return kExitUsage;
    } catch (const InputError& e) {
      err << "parkmap " << c.name << ": " << e.what() << "\n";
      return kExitBadInput;
    } catch (const IoError& e) {
      err << "parkmap " << c.name << ": " << e.what() << "\n";
      return kExitIo;
    }
  }
  err << "parkmap: unknown command '" << argv[0] << "' (see parkmap --help)\n";
  return kExitUsage;
}

}  // namespace parkmap::cli
