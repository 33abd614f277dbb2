// parkmap tune LOG... --truth TRUTH... [--validate LOG:TRUTH ...] [--tune detection|slam|all]
//              [--budget N] [--jobs J] [--params FILE] [--seed S] [--every N]
//              [--precision-floor P] [--floor-penalty W] [--sigma S] [--out DIR]
//              --params-out BEST.json
// Searches the options of a set (core/tune/tune_space.h) for the highest objective on the logs
// with truth (core/tune/tune_evaluator.h) by CMA-ES (app/tune/cmaes_search.h), from --params
// (default: the defaults). Writes BEST.json (a params file), DIR/trials.csv (every trial) and
// DIR/tune.png (the objective by trial); DIR defaults to BEST.json's folder. The validation logs
// are scored at the start and at the best, apart from the tuned ones, to show overfitting.
// Ctrl-C (SIGINT/SIGTERM) ends the search and keeps the best so far.
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <ostream>
#include <thread>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/progress_bar.h"
#include "app/cli/stop_signal.h"
#include "app/tune/cmaes_search.h"
#include "core/io/atomic_file.h"
#include "core/io/log_open.h"
#include "core/io/params_json.h"
#include "core/io/text_fields.h"
#include "core/io/tune_plot.h"
#include "core/sim/truth.h"
#include "core/tune/tune_evaluator.h"

namespace parkmap::cli {
namespace {

namespace fs = std::filesystem;

// Every number printed or written: fixed decimals, locale-independent (text_fields.h).
std::string num(double v, int digits = 3) { return fixed_decimals(v, digits); }

// The lists `--truth T...` and `--validate LOG:TRUTH...` take every argument up to the next
// option (and may be repeated); the rest goes to Args.
struct SplitArgs {
  std::vector<std::string> truths;
  std::vector<std::pair<std::string, std::string>> validate;
  Argv rest;
};

SplitArgs split_lists(const Argv& argv) {
  SplitArgs s;
  std::string list;  // "truth", "validate" or "" (not in a list)
  for (const std::string& a : argv) {
    if (a.rfind("--", 0) == 0) {
      list.clear();
      if (a == "--truth" || a == "--validate") {
        list = a.substr(2);
        continue;
      }
      s.rest.push_back(a);
      continue;
    }
    if (list == "truth") {
      s.truths.push_back(a);
    } else if (list == "validate") {
      const auto colon = a.rfind(':');
      if (colon == std::string::npos || colon == 0 || colon + 1 == a.size())
        throw UsageError("--validate: expected LOG:TRUTH, got '" + a + "'");
      s.validate.emplace_back(a.substr(0, colon), a.substr(colon + 1));
    } else {
      s.rest.push_back(a);
    }
  }
  return s;
}

void add_logs(TuneEvaluator& evaluator,
              const std::vector<std::pair<std::string, std::string>>& logs, const Params& base) {
  for (const auto& [log, truth_file] : logs) {
    auto source = open_log(log);
    evaluator.add_log(*source, load_truth_file(truth_file), truth_file, base);
  }
}

std::string score_text(const TuneScore& s, TuneSet set) {
  std::string t = "objective=" + num(s.objective) + " f1=" + num(s.f1) +
                  " precision=" + num(s.precision) + " recall=" + num(s.recall);
  if (set != TuneSet::kDetection) t += " trajectory_rmse_m=" + num(s.trajectory_rmse_m);
  return t;
}

struct TrialRow {
  SearchTrial trial;
  TuneScore score;
};

void save_trials_csv(const std::string& path, const std::vector<TunedOption>& space,
                     const std::vector<TrialRow>& rows) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "trial,generation,objective,f1,precision,recall,trajectory_rmse_m";
    for (const TunedOption& o : space) out << "," << o.name;
    out << "\n";
    for (const TrialRow& r : rows) {
      const TuneScore& s = r.score;
      out << r.trial.index << "," << r.trial.generation << "," << num(s.objective, 6) << ","
          << num(s.f1, 6) << "," << num(s.precision, 6) << "," << num(s.recall, 6) << ","
          << num(s.trajectory_rmse_m, 4);
      for (size_t i = 0; i < space.size(); ++i)
        out << "," << num(space[i].value_at(r.trial.x[i]), 6);
      out << "\n";
    }
  });
}

}  // namespace

int cmd_tune(const Argv& argv, std::ostream& out, std::ostream& err) {
  const SplitArgs lists = split_lists(argv);
  const Args args(lists.rest,
                  {"tune", "budget", "jobs", "params", "params-out", "seed", "every",
                   "precision-floor", "floor-penalty", "sigma", "out"},
                  {});
  const std::vector<std::string>& logs = args.positionals();
  if (logs.empty()) throw UsageError("expected at least one LOG");
  if (lists.truths.size() != logs.size()) {
    throw UsageError("expected one --truth per LOG: " + std::to_string(logs.size()) + " log(s), " +
                     std::to_string(lists.truths.size()) + " truth file(s)");
  }
  const std::string params_out = args.required("params-out");
  const auto set = parse_tune_set(args.value("tune").value_or("detection"));
  if (!set) throw UsageError("--tune: expected detection, slam or all");
  const long budget = args.integer("budget", 200);
  if (budget < 1) throw UsageError("--budget: expected a positive number of trials");
  const long hw = std::max(1u, std::thread::hardware_concurrency());
  const long jobs = args.integer("jobs", hw);
  if (jobs < 1) throw UsageError("--jobs: expected a positive integer");
  const long every = args.integer("every", 1);
  if (every < 1) throw UsageError("--every: expected a positive integer");
  TuneObjectiveOptions objective;
  objective.precision_floor = args.number("precision-floor", objective.precision_floor);
  objective.floor_penalty = args.number("floor-penalty", objective.floor_penalty);
  if (!(objective.precision_floor >= 0.0 && objective.precision_floor <= 1.0))
    throw UsageError("--precision-floor: expected a share in [0, 1]");
  if (!(objective.floor_penalty >= 0.0)) throw UsageError("--floor-penalty: expected >= 0");
  CmaesOptions search;
  search.budget = static_cast<int>(budget);
  search.seed = static_cast<unsigned>(args.integer("seed", 1));
  search.sigma0 = args.number("sigma", search.sigma0);
  if (!(search.sigma0 > 0.0 && search.sigma0 <= 1.0))
    throw UsageError("--sigma: expected a step in (0, 1] of each option's range");
  const Params base = args.value("params") ? load_params_file(*args.value("params")) : Params{};
  const fs::path dir = args.value("out") ? fs::path(*args.value("out"))
                       : fs::path(params_out).parent_path().empty()
                           ? fs::path(".")
                           : fs::path(params_out).parent_path();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError("cannot create " + dir.string() + ": " + ec.message());

  // From here on Ctrl-C ends the search (a request while the logs load ends it at once).
  const StopSignalScope stop_scope;
  TuneEvaluator tuned(*set, objective, static_cast<int>(every));
  TuneEvaluator validation(*set, objective, static_cast<int>(every));
  std::vector<std::pair<std::string, std::string>> pairs;
  for (size_t i = 0; i < logs.size(); ++i) pairs.emplace_back(logs[i], lists.truths[i]);
  add_logs(tuned, pairs, base);
  add_logs(validation, lists.validate, base);
  const std::vector<TunedOption> space = tune_space(*set);
  out << "tune: " << tuned.logs() << " log(s), " << tuned.scans() << " scans, " << space.size()
      << " options (" << to_string(*set) << "), budget " << budget << ", " << jobs << " job(s)"
      << (validation.logs() ? ", " + std::to_string(validation.logs()) + " validation log(s)" : "")
      << "\n";

  const std::function<bool()> stop = [] { return stop_requested(); };
  const bool tty = &err == &std::cerr && isatty(STDERR_FILENO);
  ProgressBar bar(tty ? &err : nullptr, budget, "trials");
  std::vector<TrialRow> rows;
  TuneScore last;
  double best = -1e300;
  const auto objective_at = [&](const std::vector<double>& x) {
    last = tuned.score(params_at(base, space, x), static_cast<int>(jobs), stop);
    return last.objective;
  };
  const auto on_trial = [&](const SearchTrial& t) {
    rows.push_back({t, last});
    best = std::max(best, t.value);
    bar.update(static_cast<int64_t>(rows.size()), false, "best " + num(best));
  };
  const SearchResult result =
      cmaes_maximise(objective_at, unit_point(base, space), search, on_trial, stop);
  bar.update(static_cast<int64_t>(rows.size()), true, "best " + num(best));
  if (rows.empty()) {
    err << "parkmap tune: stopped before the first trial finished; nothing written\n";
    return kExitOk;
  }

  const TrialRow& start = rows.front();
  const TrialRow& top = rows[result.best];
  const Params best_params = params_at(base, space, top.trial.x);
  save_params_file(params_out, best_params);
  save_trials_csv((dir / "trials.csv").string(), space, rows);
  TunePlotSeries plot;
  for (const TrialRow& r : rows) plot.values.push_back(r.score.objective);
  plot.title = "parkmap tune: " + std::string(to_string(*set)) + ", " +
               std::to_string(rows.size()) + " trials";
  plot.y_label = "objective (F1, precision floor " + num(objective.precision_floor, 2) + ")";
  save_tune_plot((dir / "tune.png").string(), plot);

  if (result.stopped) out << "stopped after " << rows.size() << " trial(s): kept the best so far\n";
  out << "start " << score_text(start.score, *set) << "\n";
  out << "best  " << score_text(top.score, *set) << " (trial " << top.trial.index << " of "
      << rows.size() << ")\n";
  if (validation.logs()) {
    // Scored once each, after the search: they play no part in it.
    const TuneScore v0 =
        validation.score(params_at(base, space, start.trial.x), static_cast<int>(jobs));
    const TuneScore v1 = validation.score(best_params, static_cast<int>(jobs));
    out << "validation start " << score_text(v0, *set) << "\n";
    out << "validation best  " << score_text(v1, *set) << "\n";
  }
  const Params start_params = params_at(base, space, start.trial.x);
  for (const TunedOption& o : space) {
    const double a = option_value(start_params, o.name), b = option_value(best_params, o.name);
    if (a != b) out << "moved " << o.name << " " << num(a, 4) << " -> " << num(b, 4) << "\n";
  }
  out << "wrote " << params_out << ", " << (dir / "trials.csv").string() << ", "
      << (dir / "tune.png").string() << "\n";
  return kExitOk;
}

}  // namespace parkmap::cli
