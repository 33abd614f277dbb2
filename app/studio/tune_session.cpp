#include "app/studio/tune_session.h"

#include <algorithm>
#include <exception>

namespace parkmap::studio {

TuneSession::TuneSession(QObject* parent) : QObject(parent) {}

TuneSession::~TuneSession() {
  stop_ = true;
  join();
}

void TuneSession::join() {
  if (thread_.joinable()) thread_.join();
}

bool TuneSession::start(TuneInput input, const TuneRequest& request) {
  if (running_) return false;
  join();  // the previous search's thread has posted its last message
  stop_ = false;
  running_ = true;
  done_ = 0;
  thread_ = std::thread([this, input = std::move(input), request] { run(input, request); });
  return true;
}

void TuneSession::run(const TuneInput& input, const TuneRequest& request) {
  // Every report goes to the GUI thread through the event loop; once this object is destroyed
  // (it waits for this thread first) the reports still queued are dropped with it.
  const auto post = [this](auto f) { QMetaObject::invokeMethod(this, f, Qt::QueuedConnection); };
  const auto fail = [&](const QString& message) {
    post([this, message] {
      running_ = false;
      emit failed(message);
    });
  };
  if (!input.truth) return fail(tr("Tune: no truth is loaded for this log"));
  if (input.log.records.empty()) return fail(tr("Tune: the log has no scans"));
  const std::function<bool()> stop = [this] { return stop_.load(); };
  TuneObjectiveOptions objective;
  objective.precision_floor = request.precision_floor;
  const int jobs = request.jobs > 0
                       ? request.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::vector<TunedOption> space = tune_space(request.set);
  auto out = std::make_shared<TuneOutcome>();
  out->set = request.set;
  out->budget = request.budget;
  try {
    // The same evaluator and search as `parkmap tune` (cmd_tune.cpp), on one log.
    TuneEvaluator evaluator(request.set, objective);
    LoadedLogSource source(input.log);
    evaluator.add_log(source, *input.truth, input.truth_name, input.base);
    const int scans = static_cast<int>(evaluator.scans());
    const int options = static_cast<int>(space.size());
    post([this, request, scans, options] { emit started(request.budget, scans, options); });

    CmaesOptions search;
    search.budget = request.budget;
    search.seed = request.seed;
    TuneScore last;
    double best = -1e300;
    const auto objective_at = [&](const std::vector<double>& x) {
      last = evaluator.score(params_at(input.base, space, x), jobs, stop);
      return last.objective;
    };
    const auto on_trial = [&](const SearchTrial& t) {
      out->trials.push_back({t, last});
      best = std::max(best, t.value);
      const int done = static_cast<int>(out->trials.size());
      const double start = out->trials.front().score.objective;
      post([this, done, budget = request.budget, value = t.value, best, start] {
        done_ = done;
        emit progress(done, budget, value, best, start);
      });
    };
    const SearchResult result =
        cmaes_maximise(objective_at, unit_point(input.base, space), search, on_trial, stop);
    out->best = result.best;
    out->stopped = result.stopped;
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  if (out->trials.empty()) return fail(tr("Tune cancelled before the first trial finished"));

  out->start_params = params_at(input.base, space, out->trials.front().trial.x);
  out->best_params = params_at(input.base, space, out->trials[out->best].trial.x);
  for (const TunedOption& o : space) {
    const double a = option_value(out->start_params, o.name);
    const double b = option_value(out->best_params, o.name);
    if (a != b) out->moved.push_back({o.name, a, b});
  }
  post([this, out] {
    outcome_ = std::make_unique<TuneOutcome>(std::move(*out));
    running_ = false;
    emit finished(outcome_->stopped);
  });
}

}  // namespace parkmap::studio
