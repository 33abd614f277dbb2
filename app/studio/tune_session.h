#pragma once
// TuneSession: Tools > Tune's search (issue 21 item 3), the one `parkmap tune` runs
// (app/cli/cmd_tune.cpp): the options of a set (core/tune/tune_space.h) scored on the open log
// against its truth (core/tune/tune_evaluator.h) by CMA-ES (app/tune/cmaes_search.h), on a
// thread of its own. It reports each trial (progress), keeps the result (the start's and the
// best trial's scores and params, the options moved) and stops on cancel() or destruction,
// keeping the best so far. A QObject of the GUI thread: call it and receive its signals there.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "app/studio/loaded_log.h"
#include "app/tune/cmaes_search.h"
#include "core/sim/truth.h"
#include "core/tune/tune_evaluator.h"

namespace parkmap::studio {

// What the user chooses in the dialog.
struct TuneRequest {
  TuneSet set = TuneSet::kDetection;
  int budget = 200;               // trials, the start included
  double precision_floor = 0.97;  // below it the objective is F1 less the shortfall
  int jobs = 0;                   // scoring threads; 0: every core
  unsigned seed = 1;
};

// What a tune runs on: copies of the open log, its truth and the params to start from.
struct TuneInput {
  LoadedLog log;
  std::shared_ptr<const Truth> truth;
  std::string truth_name;  // the truth file's name, for error messages
  Params base;             // the start; options outside the set keep these values
};

struct TuneTrialScore {
  SearchTrial trial;
  TuneScore score;
};

// An option the best trial moved from the start (values in the option's unit).
struct MovedOption {
  std::string name;
  double from = 0.0, to = 0.0;
};

struct TuneOutcome {
  TuneSet set = TuneSet::kDetection;
  int budget = 0;
  std::vector<TuneTrialScore> trials;  // in the order evaluated; trials[0] is the start
  size_t best = 0;                     // index into trials
  bool stopped = false;                // cancelled before the budget
  Params start_params, best_params;
  std::vector<MovedOption> moved;  // in the set's order

  const TuneScore& start() const { return trials.front().score; }
  const TuneScore& best_score() const { return trials[best].score; }
};

class TuneSession : public QObject {
  Q_OBJECT

 public:
  explicit TuneSession(QObject* parent = nullptr);
  // Stops a running search and waits for its thread (a trial's scoring ends at its next scan).
  ~TuneSession() override;

  // Starts a search in the background; false (nothing started) while one runs. Emits started,
  // then progress per trial, then finished (or failed: no truth, a log without scans, or no
  // trial done before a cancel).
  bool start(TuneInput input, const TuneRequest& request);
  // Ends the search after the trial in progress is abandoned; the trials done are kept.
  void cancel() { stop_ = true; }
  bool running() const { return running_; }
  // The last finished search (null before one finished).
  const TuneOutcome* outcome() const { return outcome_.get(); }
  // Trials done so far in the running (or last) search.
  int trials_done() const { return done_; }

 signals:
  void started(int budget, int scans, int options);
  // After each trial: `done` of `budget` trials, this trial's objective, the best so far and
  // the start's.
  void progress(int done, int budget, double objective, double best_objective,
                double start_objective);
  void finished(bool stopped);
  void failed(QString message);

 private:
  void run(const TuneInput& input, const TuneRequest& request);
  void join();

  std::thread thread_;
  std::atomic<bool> stop_{false};
  bool running_ = false;
  int done_ = 0;
  std::unique_ptr<TuneOutcome> outcome_;
};

}  // namespace parkmap::studio
