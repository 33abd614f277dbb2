#include "app/studio/tune_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace parkmap::studio {

namespace {
constexpr TuneSet kSets[] = {TuneSet::kDetection, TuneSet::kSlam, TuneSet::kAll};
}  // namespace

QString describe_score(const TuneScore& s, TuneSet set) {
  QString t = QStringLiteral("objective %1, F1 %2 (precision %3, recall %4)")
                  .arg(s.objective, 0, 'f', 3)
                  .arg(s.f1, 0, 'f', 3)
                  .arg(s.precision, 0, 'f', 3)
                  .arg(s.recall, 0, 'f', 3);
  if (set != TuneSet::kDetection)
    t += QStringLiteral(", trajectory RMSE %1 m").arg(s.trajectory_rmse_m, 0, 'f', 3);
  return t;
}

TuneDialog::TuneDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Tune parameters"));
  session_ = new TuneSession(this);

  set_ = new QComboBox(this);
  set_->addItem(tr("detection (stage-2 F1 per scan, as eval-detect)"));
  set_->addItem(tr("slam (the final map, as eval --log)"));
  set_->addItem(tr("all (detection and slam, the final map)"));
  budget_ = new QSpinBox(this);
  budget_->setRange(1, 100000);
  budget_->setSuffix(tr(" trials"));
  floor_ = new QDoubleSpinBox(this);
  floor_->setRange(0.0, 1.0);
  floor_->setDecimals(3);
  floor_->setSingleStep(0.01);
  floor_->setToolTip(tr("Below this precision the objective is F1 less the shortfall"));
  auto* form = new QFormLayout;
  form->addRow(tr("Tune"), set_);
  form->addRow(tr("Budget"), budget_);
  form->addRow(tr("Precision floor"), floor_);

  start_ = new QPushButton(tr("Start"), this);
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setToolTip(tr("Stops the search and keeps the best trial so far"));
  auto* run_row = new QHBoxLayout;
  run_row->addWidget(start_);
  run_row->addWidget(cancel_);
  run_row->addStretch(1);

  progress_ = new QProgressBar(this);
  progress_->setFormat(tr("%v / %m trials"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  best_ = new QLabel(tr("Start a search on the open log and its truth."), this);
  plot_ = new TrialPlot(this);
  result_ = new QLabel(this);
  result_->setWordWrap(true);
  result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  moved_ = new QPlainTextEdit(this);
  moved_->setReadOnly(true);
  moved_->setPlaceholderText(tr("The options the best trial moved appear here."));
  moved_->setMinimumHeight(90);

  apply_ = new QPushButton(tr("Apply"), this);
  apply_->setToolTip(tr("The parameters panel takes the best trial's values; the log re-runs"));
  undo_ = new QPushButton(tr("Undo apply"), this);
  undo_->setToolTip(tr("Back to the parameters before the last Apply"));
  close_ = new QPushButton(tr("Close"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(apply_);
  buttons->addWidget(undo_);
  buttons->addStretch(1);
  buttons->addWidget(close_);

  auto* column = new QVBoxLayout(this);
  column->addLayout(form);
  column->addLayout(run_row);
  column->addWidget(progress_);
  column->addWidget(best_);
  column->addWidget(plot_, 1);
  column->addWidget(result_);
  column->addWidget(moved_);
  column->addLayout(buttons);
  resize(560, 520);

  set_request(TuneRequest{});
  set_running(false);
  apply_->setEnabled(false);
  undo_->setEnabled(false);

  connect(start_, &QPushButton::clicked, this, [this] {
    plot_->reset(budget_->value());
    result_->clear();
    moved_->clear();
    progress_->setRange(0, budget_->value());
    progress_->setValue(0);
    best_->setText(tr("Reading the log and its truth ..."));
    apply_->setEnabled(false);
    set_running(true);
    emit start_requested(request());
  });
  connect(cancel_, &QPushButton::clicked, session_, &TuneSession::cancel);
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (const TuneOutcome* o = session_->outcome()) emit apply_requested(o->best_params);
  });
  connect(undo_, &QPushButton::clicked, this, &TuneDialog::undo_requested);
  connect(close_, &QPushButton::clicked, this, &TuneDialog::reject);
  connect(session_, &TuneSession::started, this, [this](int budget, int scans, int options) {
    progress_->setRange(0, budget);
    best_->setText(tr("Searching %1 options on %2 scans ...").arg(options).arg(scans));
  });
  connect(session_, &TuneSession::progress, this, &TuneDialog::on_progress);
  connect(session_, &TuneSession::finished, this, &TuneDialog::on_finished);
  connect(session_, &TuneSession::failed, this, [this](const QString& message) {
    set_running(false);
    best_->setText(message);
  });
}

TuneRequest TuneDialog::request() const {
  TuneRequest r;
  r.set = kSets[std::max(0, set_->currentIndex())];
  r.budget = budget_->value();
  r.precision_floor = floor_->value();
  return r;
}

void TuneDialog::set_request(const TuneRequest& r) {
  for (int i = 0; i < 3; ++i) {
    if (kSets[i] == r.set) set_->setCurrentIndex(i);
  }
  budget_->setValue(r.budget);
  floor_->setValue(r.precision_floor);
}

void TuneDialog::set_undo_enabled(bool on) { undo_->setEnabled(on); }

void TuneDialog::reject() {
  session_->cancel();  // the trials done stay: reopening shows the result
  QDialog::reject();
}

void TuneDialog::set_running(bool on) {
  start_->setEnabled(!on);
  cancel_->setEnabled(on);
  set_->setEnabled(!on);
  budget_->setEnabled(!on);
  floor_->setEnabled(!on);
}

void TuneDialog::on_progress(int done, int budget, double objective, double best, double start) {
  progress_->setRange(0, budget);
  progress_->setValue(done);
  best_->setText(tr("Best objective %1 (start %2) after %3 of %4 trials")
                     .arg(best, 0, 'f', 3)
                     .arg(start, 0, 'f', 3)
                     .arg(done)
                     .arg(budget));
  plot_->add_trial(objective);
}

void TuneDialog::on_finished() {
  set_running(false);
  const TuneOutcome* o = session_->outcome();
  if (!o) return;
  const int n = static_cast<int>(o->trials.size());
  QString text =
      o->stopped
          ? tr("Cancelled after %1 of %2 trials: the best so far is kept.\n").arg(n).arg(o->budget)
          : tr("Done: %1 trials.\n").arg(n);
  text += tr("Start: %1\n").arg(describe_score(o->start(), o->set));
  text += tr("Best (trial %1): %2")
              .arg(o->trials[o->best].trial.index)
              .arg(describe_score(o->best_score(), o->set));
  result_->setText(text);
  QStringList lines;
  for (const MovedOption& m : o->moved) {
    lines << QStringLiteral("%1  %2 -> %3")
                 .arg(QString::fromStdString(m.name))
                 .arg(m.from, 0, 'g', 4)
                 .arg(m.to, 0, 'g', 4);
  }
  if (lines.isEmpty()) lines << tr("(no option moved: the start is the best trial)");
  moved_->setPlainText(lines.join('\n'));
  apply_->setEnabled(!o->moved.empty());
}

}  // namespace parkmap::studio
