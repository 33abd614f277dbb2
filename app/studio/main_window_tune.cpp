// MainWindow's Tools > Tune... and its undo (issue 21 item 3; split from main_window.cpp to keep
// it short). The search itself is TuneSession's; this only wires the dialog to the worker's log
// and the parameters panel.
#include <QAction>
#include <QMenu>
#include <QStatusBar>

#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/tune_dialog.h"
#include "widgets/param_panel.h"

namespace parkmap::studio {

void MainWindow::build_tune_actions(QMenu* tools) {
  tools->setToolTipsVisible(true);  // the disabled Tune... says why
  tools->addSeparator();
  tune_action_ = tools->addAction(tr("&Tune..."), this, [this] { show_tune_dialog(); });
  undo_tune_action_ =
      tools->addAction(tr("&Undo tuned parameters"), this, &MainWindow::undo_tuned_params);
  undo_tune_action_->setShortcut(QKeySequence::Undo);
  update_tune_actions();
}

void MainWindow::update_tune_actions() {
  if (!tune_action_) return;
  const bool truth = traits_applied_ && traits_.has_truth;
  tune_action_->setEnabled(truth);
  tune_action_->setToolTip(
      truth ? tr("Search the parameters for the best score against the truth (parkmap tune)")
            : tr("Needs a truth: open a log with NAME.truth.json beside it, or File > Open truth"));
  undo_tune_action_->setEnabled(params_undo_.can_undo());
  if (tune_dialog_) tune_dialog_->set_undo_enabled(params_undo_.can_undo());
}

TuneDialog* MainWindow::show_tune_dialog() {
  if (!tune_dialog_) {
    tune_dialog_ = new TuneDialog(this);
    connect(tune_dialog_, &TuneDialog::start_requested, this, &MainWindow::start_tune);
    connect(tune_dialog_, &TuneDialog::apply_requested, this, &MainWindow::apply_tuned_params);
    connect(tune_dialog_, &TuneDialog::undo_requested, this, &MainWindow::undo_tuned_params);
    update_tune_actions();
  }
  tune_dialog_->show();  // not modal: the window plays on while the search runs
  tune_dialog_->raise();
  return tune_dialog_;
}

void MainWindow::start_tune(const TuneRequest& request) {
  if (!tune_dialog_) return;
  auto input = std::make_shared<TuneInput>();
  input->base = params_->params();
  // The log and truth belong to the worker's thread: copy them there (the records are shared,
  // not copied), then start in this thread.
  worker_->post([this, w = worker_, input, request] {
    input->log = w->log();
    input->truth = w->truth();
    input->truth_name = w->truth_name().toStdString();
    QMetaObject::invokeMethod(this, [this, input, request] {
      if (tune_dialog_) tune_dialog_->session()->start(std::move(*input), request);
    });
  });
}

void MainWindow::apply_tuned_params(const Params& params) {
  params_undo_.push(params_->params());
  params_->set_params(params);  // emits params_changed: the worker re-runs the log
  statusBar()->showMessage(tr("Tuned parameters applied (Tools > Undo tuned parameters)"), 10000);
  update_tune_actions();
}

void MainWindow::undo_tuned_params() {
  const std::optional<Params> before = params_undo_.pop();
  if (!before) return;
  params_->set_params(*before);
  statusBar()->showMessage(tr("Parameters restored to those before the tune"), 10000);
  update_tune_actions();
}

}  // namespace parkmap::studio
