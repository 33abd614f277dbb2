#include "app/studio/serial_live_session.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QMenu>
#include <QSettings>
#include <QStatusBar>
#include <QToolButton>

#include "app/studio/connect_dialog.h"
#include "app/studio/live_indicator.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/serial_live_source.h"

namespace parkmap::studio {

SerialLiveSession::SerialLiveSession(QWidget* window, PipelineWorker* worker, QMenu* menu,
                                     QStatusBar* status_bar)
    : QObject(window), window_(window), worker_(worker) {
  source_ = new SerialLiveSource(this);
  if (menu) {
    menu->addSeparator();
    connect_action_ = menu->addAction(tr("&Connect to scanner..."));
    connect(connect_action_, &QAction::triggered, this, &SerialLiveSession::choose_and_connect);
    disconnect_action_ = menu->addAction(tr("&Disconnect scanner"));
    disconnect_action_->setEnabled(false);
    connect(disconnect_action_, &QAction::triggered, this, &SerialLiveSession::disconnect_scanner);
  }
  if (status_bar) {
    indicator_ = new LiveIndicator;
    indicator_->setVisible(false);
    status_bar->addPermanentWidget(indicator_);
    connect(indicator_, &LiveIndicator::record_toggled, this,
            [this](bool on) { set_recording(on); });
    connect(source_, &SerialLiveSource::stats_changed, indicator_, &LiveIndicator::set_stats);
    connect(source_, &SerialLiveSource::log_message, indicator_, &LiveIndicator::set_message);
  }
  connect(source_, &SerialLiveSource::log_message, this, &SerialLiveSession::message);
  connect(source_, &SerialLiveSource::scan_received, this, [this](const ScanRecord& rec) {
    if (!worker_) return;
    const bool first = first_scan_;
    first_scan_ = false;
    PipelineWorker* w = worker_;
    // Live view follows the newest scan: start playing with the first one.
    worker_->post([w, rec, first] {
      w->push_record(rec);
      if (first && !w->playing()) w->play();
    });
  });
}

SerialLiveSession::~SerialLiveSession() { disconnect_scanner(); }

void SerialLiveSession::choose_and_connect() {
  ConnectDialog dialog(window_);
  QSettings s;
  SerialSettings last = settings_;
  if (last.port.isEmpty()) last.port = s.value("live/port").toString();
  last.baud = s.value("live/baud", last.baud).toInt();
  dialog.set_settings(last);
  if (dialog.exec() != QDialog::Accepted) return;
  const SerialSettings chosen = dialog.settings();
  s.setValue("live/port", chosen.port);
  s.setValue("live/baud", chosen.baud);
  connect_to(chosen);
}

void SerialLiveSession::connect_to(const SerialSettings& settings) {
  settings_ = settings;
  first_scan_ = true;
  if (worker_) {
    PipelineWorker* w = worker_;
    const QString name = QStringLiteral("live %1").arg(settings.port);
    worker_->post([w, name] { w->open_live(name); });
  }
  if (indicator_) indicator_->setVisible(true);
  if (connect_action_) connect_action_->setEnabled(false);
  if (disconnect_action_) disconnect_action_->setEnabled(true);
  source_->start(settings);
}

void SerialLiveSession::disconnect_scanner() {
  if (!source_) return;
  source_->stop();
  if (connect_action_) connect_action_->setEnabled(true);
  if (disconnect_action_) disconnect_action_->setEnabled(false);
  if (indicator_) indicator_->set_stats(source_->stats());
}

bool SerialLiveSession::set_recording(bool on, const QString& path) {
  if (!on) {
    QString error;
    const bool ok = source_->stop_recording(&error);
    if (!ok) emit message(tr("Recording failed: %1").arg(error));
    return ok;
  }
  QString file = path;
  if (file.isEmpty()) {
    const QString suggested =
        QDir::home().filePath(QDateTime::currentDateTime().toString("'lms-'yyyyMMdd-HHmmss'.lms'"));
    file = QFileDialog::getSaveFileName(window_, tr("Record live session"), suggested,
                                        tr("Native LMS recordings (*.lms)"));
  }
  QString error;
  const bool ok = !file.isEmpty() && source_->start_recording(file, &error);
  if (!ok && !file.isEmpty()) emit message(tr("Cannot record: %1").arg(error));
  if (indicator_) indicator_->set_stats(source_->stats());
  return ok;
}

}  // namespace parkmap::studio
