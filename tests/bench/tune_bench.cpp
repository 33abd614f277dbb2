// `parkmap tune`'s cost (issue 21 target: a 200-trial tune on 4 logs of 600 scans in under 5
// minutes on 2 cores): one trial (detection on the 4 x 600 scans, scored) on 1 and 2 threads,
// and the whole 200-trial search on 2 threads. The logs: the surface-lot, garage, angled and
// campus presets, seed 1, 600 scans each, simulated once into the temporary folder.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "app/tune/cmaes_search.h"
#include "core/io/log_open.h"
#include "core/sim/presets.h"
#include "core/sim/simulated_log.h"
#include "core/tune/detection_score.h"
#include "core/tune/tune_space.h"

namespace parkmap {
namespace {

const std::vector<DetectionCase>& tune_cases() {
  static const std::vector<DetectionCase> cases = [] {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("tune_bench-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::vector<DetectionCase> out;
    for (const char* preset : {"surface-lot", "garage", "angled", "campus"}) {
      SimOptions o;
      o.scans = 600;
      const std::string log = (dir / (std::string(preset) + ".log")).string();
      const std::string truth = (dir / (std::string(preset) + ".truth.json")).string();
      write_simulated_log(preset_layout(preset), o, 1, log, truth);
      auto source = open_log(log);
      out.push_back(make_detection_case(*source, load_truth_file(truth), truth));
    }
    fs::remove_all(dir);
    return out;
  }();
  return cases;
}

void BM_TuneTrial4x600(benchmark::State& state) {
  const auto& cases = tune_cases();
  const Params p;
  double f1 = 0.0;
  for (auto _ : state) {
    const DetectionEval e = score_detection(cases, p, static_cast<int>(state.range(0)));
    f1 = f1_score(e.stage2.precision(), e.stage2.recall());
  }
  state.counters["f1"] = f1;
  state.counters["scans"] = 2400;
}
BENCHMARK(BM_TuneTrial4x600)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Tune200Trials4x600(benchmark::State& state) {
  const auto& cases = tune_cases();
  const auto space = tune_space(TuneSet::kDetection);
  Params start;  // the defaults with the main options off, as a user might start
  start.gating.support_threshold *= 1.3;
  start.histogram.peak_threshold *= 0.7;
  double best = 0.0;
  for (auto _ : state) {
    CmaesOptions o;
    o.budget = 200;
    const SearchResult r = cmaes_maximise(
        [&](const std::vector<double>& x) {
          const DetectionEval e = score_detection(cases, params_at(start, space, x), 2);
          return tune_objective(e.stage2.precision(), e.stage2.recall(), {});
        },
        unit_point(start, space), o);
    best = r.trials[r.best].value;
  }
  state.counters["best_objective"] = best;
}
BENCHMARK(BM_Tune200Trials4x600)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace parkmap
