// parkmap simulate: a car park layout (preset or JSON file) -> CARMEN log + truth.json.
#include <cmath>
#include <iomanip>
#include <optional>
#include <ostream>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/sim/presets.h"
#include "core/sim/sim_options_json.h"
#include "core/sim/simulated_log.h"
#include "core/sim/simulator.h"

namespace parkmap::cli {
namespace {

constexpr const char* kUsage =
    "Usage: parkmap simulate --preset NAME | --layout FILE --out LOG --truth TRUTH\n"
    "                        [--seed S] [--scans N | --duration SECONDS]\n"
    "                        [--resolution-deg 0.5|1] [--sim-options FILE]\n"
    "                        [--noiseless] [--perfect-odometry] [--write-layout FILE]\n"
    "                        [--revisit-of TRUTH1 [--churn F] [--churn-seed S]]\n"
    "       parkmap simulate --list-presets\n"
    "Writes a CARMEN log (ODOM + ROBOTLASER1; gzip when LOG ends in .gz) and truth.json.\n"
    "Default length: one lap of the layout's drive (30-60 s for the presets).\n"
    "--revisit-of: a later visit of the car park whose first visit's truth is TRUTH1 (same\n"
    "layout and options): each of its cars stays exactly where it was with probability 1 - F\n"
    "or leaves with probability F, each of its empty bays fills with probability F (default\n"
    "F 0.3, S 1); the truth lists stayed, left, arrived and the empty bays, same frame.\n";

}  // namespace

int cmd_simulate(const Argv& argv, std::ostream& out, std::ostream& err) {
  Args args(argv,
            {"preset", "layout", "seed", "out", "truth", "scans", "duration", "resolution-deg",
             "sim-options", "write-layout", "revisit-of", "churn", "churn-seed"},
            {"list-presets", "noiseless", "perfect-odometry"});
  if (!args.positionals().empty()) {
    throw UsageError("unexpected argument '" + args.positionals().front() + "'");
  }
  if (args.flag("list-presets")) {
    for (const auto& name : preset_names()) {
      out << std::left << std::setw(16) << name << " " << preset_layout(name).description << "\n";
    }
    return kExitOk;
  }
  const auto preset = args.value("preset");
  const auto layout_file = args.value("layout");
  if (preset.has_value() == layout_file.has_value()) {
    if (argv.empty()) err << kUsage;
    throw UsageError("expected exactly one of --preset NAME and --layout FILE");
  }
  if (args.value("scans") && args.value("duration")) {
    throw UsageError("--scans and --duration exclude each other");
  }
  const std::string log_path = args.required("out");
  const std::string truth_path = args.required("truth");
  const long seed = args.integer("seed", 1);
  if (seed < 0) throw UsageError("--seed: expected a non-negative integer");

  const Layout layout = preset ? preset_layout(*preset) : load_layout_file(*layout_file);
  SimOptions options;
  if (auto file = args.value("sim-options")) options = load_sim_options_file(*file);
  if (args.value("scans")) {
    const long n = args.integer("scans", 0);
    if (n < 1 || n > 10'000'000) throw UsageError("--scans: expected 1 to 10000000");
    options.scans = static_cast<int>(n);
    options.duration_s = 0.0;
  }
  if (args.value("duration")) {
    const double d = args.number("duration", 0.0);
    if (!(d > 0.0) || d > 1e6) throw UsageError("--duration: expected seconds > 0");
    options.duration_s = d;
    options.scans = 0;
  }
  if (args.value("resolution-deg")) {
    const double r = args.number("resolution-deg", 1.0);
    if (std::abs(r - 0.5) > 1e-9 && std::abs(r - 1.0) > 1e-9) {
      throw UsageError("--resolution-deg: expected 0.5 or 1");
    }
    options.resolution_deg = r;
  }
  if (args.flag("noiseless")) options.noiseless_scanner();
  if (args.flag("perfect-odometry")) options.perfect_odometry();
  if (auto file = args.value("write-layout")) save_layout_file(*file, layout);

  const auto revisit_of = args.value("revisit-of");
  if (!revisit_of && (args.value("churn") || args.value("churn-seed"))) {
    throw UsageError("--churn and --churn-seed need --revisit-of TRUTH");
  }
  std::optional<RevisitScene> revisit;
  if (revisit_of) {
    RevisitOptions ro;
    ro.churn = args.number("churn", ro.churn);
    if (!(ro.churn >= 0.0 && ro.churn <= 1.0)) throw UsageError("--churn: expected 0 to 1");
    const long churn_seed = args.integer("churn-seed", 1);
    if (churn_seed < 0) throw UsageError("--churn-seed: expected a non-negative integer");
    ro.churn_seed = static_cast<uint64_t>(churn_seed);
    revisit = make_revisit(layout, Simulator::world_in_layout(layout, options),
                           load_truth_file(*revisit_of), ro, *revisit_of);
    revisit->record.of = *revisit_of;
  }

  const std::string origin = preset ? "preset " + *preset : "layout " + *layout_file;
  const SimulatedLogSummary s =
      write_simulated_log(layout, options, static_cast<uint64_t>(seed), log_path, truth_path,
                          origin, revisit ? &*revisit : nullptr);
  out << "simulated " << origin << ", seed " << seed << ": " << s.scans << " scans x " << s.beams
      << " beams, " << std::fixed << std::setprecision(1) << s.duration_s << " s, " << s.vehicles
      << " vehicles, drove " << s.path_length_m << " m, odometry end error " << std::setprecision(2)
      << s.odometry_final_error_m << " m\n"
      << "wrote " << log_path << " and " << truth_path << "\n";
  if (revisit) {
    int empty = 0;
    for (const auto& b : revisit->scene.bays) empty += b.car < 0 ? 1 : 0;
    out << "revisit of " << *revisit_of << ": stayed=" << revisit->record.stayed.size()
        << " left=" << revisit->record.left.size() << " arrived=" << revisit->record.arrived.size()
        << " empty_bays=" << empty << "\n";
  }
  return kExitOk;
}

}  // namespace parkmap::cli
