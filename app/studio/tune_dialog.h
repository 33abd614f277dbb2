#pragma once
// Tools > Tune... (issue 21 item 3): choose what to tune (detection / slam / all), the budget and
// the precision floor; Start runs a TuneSession (the search of `parkmap tune`) in the background
// with a progress bar (trials done / budget), the best and the start's objective and a plot of
// every trial's objective; Cancel keeps the best so far. When done: the start's and the best
// trial's scores and the options moved (old -> new); Apply hands the best params to the window
// (the parameters panel takes them, the pipeline re-runs), Undo goes back. Not modal; closing it
// cancels a running search. GUI thread only.
#include <QDialog>

#include "app/studio/trial_plot.h"
#include "app/studio/tune_session.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace parkmap::studio {

class TuneDialog : public QDialog {
  Q_OBJECT

 public:
  explicit TuneDialog(QWidget* parent = nullptr);

  TuneSession* session() const { return session_; }
  // The choices shown (jobs: every core).
  TuneRequest request() const;
  void set_request(const TuneRequest& request);
  // Whether Undo has something to go back to (the window's ParamsUndo).
  void set_undo_enabled(bool on);

  // For tests.
  QPushButton* start_button() const { return start_; }
  QPushButton* cancel_button() const { return cancel_; }
  QPushButton* apply_button() const { return apply_; }
  QPushButton* undo_button() const { return undo_; }
  QProgressBar* progress_bar() const { return progress_; }
  QLabel* best_label() const { return best_; }
  QLabel* result_label() const { return result_; }
  QPlainTextEdit* moved_list() const { return moved_; }
  TrialPlot* plot() const { return plot_; }

 signals:
  // Start clicked: the window snapshots the open log and truth and calls session()->start().
  void start_requested(parkmap::studio::TuneRequest request);
  // Apply clicked: the best trial's params.
  void apply_requested(parkmap::Params params);
  void undo_requested();

 public slots:
  void reject() override;  // Close, Esc, the title bar's close: cancels a running search

 private:
  void set_running(bool on);
  void on_progress(int done, int budget, double objective, double best, double start);
  void on_finished();

  TuneSession* session_ = nullptr;
  QComboBox* set_ = nullptr;
  QSpinBox* budget_ = nullptr;
  QDoubleSpinBox* floor_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* undo_ = nullptr;
  QPushButton* close_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* best_ = nullptr;
  QLabel* result_ = nullptr;
  QPlainTextEdit* moved_ = nullptr;
  TrialPlot* plot_ = nullptr;
};

// "objective 0.812, F1 0.85 (P 0.97 R 0.76)" (+ the trajectory RMSE for slam / all).
QString describe_score(const TuneScore& score, TuneSet set);

}  // namespace parkmap::studio
