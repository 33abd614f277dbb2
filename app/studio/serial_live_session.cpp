#include "app/studio/serial_live_session.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QMenu>
#include <QSettings>
#include <QStatusBar>
#include <QThread>
#include <QToolButton>
#include <atomic>
#include <memory>
#include <mutex>

#include "app/studio/connect_dialog.h"
#include "app/studio/live_indicator.h"
#include "app/studio/pipeline_worker.h"

namespace parkmap::studio {

template <class F>
void SerialLiveSession::in_io_thread(F&& f) {
  QMetaObject::invokeMethod(source_, std::forward<F>(f), Qt::BlockingQueuedConnection);
}

SerialLiveSession::SerialLiveSession(QWidget* window, PipelineWorker* worker, QMenu* menu,
                                     QStatusBar* status_bar)
    : QObject(window), window_(window), worker_(worker) {
  io_thread_ = new QThread(this);
  io_thread_->setObjectName("serial-io");
  source_ = new SerialLiveSource;
  source_->moveToThread(io_thread_);
  io_thread_->start();

  if (menu) {
    menu->addSeparator();
    connect_action_ = menu->addAction(tr("&Connect to scanner..."));
    connect(connect_action_, &QAction::triggered, this, &SerialLiveSession::choose_and_connect);
    disconnect_action_ = menu->addAction(tr("&Disconnect scanner"));
    disconnect_action_->setEnabled(false);
    connect(disconnect_action_, &QAction::triggered, this, &SerialLiveSession::disconnect_scanner);
  }
  connect(source_, &SerialLiveSource::stats_changed, this, [this](const LiveStats& s) {
    stats_ = s;
    if (indicator_) indicator_->set_stats(s);
  });
  if (status_bar) {
    indicator_ = new LiveIndicator;
    indicator_->setVisible(false);
    status_bar->addPermanentWidget(indicator_);
    connect(indicator_, &LiveIndicator::record_toggled, this,
            [this](bool on) { set_recording(on); });
    connect(source_, &SerialLiveSource::log_message, indicator_, &LiveIndicator::set_message);
  }
  connect(source_, &SerialLiveSource::log_message, this, &SerialLiveSession::message);
  // Straight from the I/O thread into the worker's queue: the UI thread is not in the way. The
  // worker may be destroyed first (window teardown): the mutex-guarded pointer says when.
  struct WorkerRef {
    std::mutex mutex;
    PipelineWorker* worker = nullptr;
  };
  auto ref = std::make_shared<WorkerRef>();
  ref->worker = worker;
  if (worker) {
    connect(
        worker, &QObject::destroyed, source_,
        [ref] {
          const std::lock_guard<std::mutex> lock(ref->mutex);
          ref->worker = nullptr;
        },
        Qt::DirectConnection);
  }
  auto first = std::make_shared<std::atomic<bool>>(true);
  connect(
      source_, &SerialLiveSource::scan_received, source_,
      [ref, first](const ScanRecord& rec) {
        const std::lock_guard<std::mutex> lock(ref->mutex);
        PipelineWorker* w = ref->worker;
        if (!w) return;
        const bool is_first = first->exchange(false);
        // Live view follows the newest scan: start playing with the first one.
        w->post([w, rec, is_first] {
          w->push_record(rec);
          if (is_first && !w->playing()) w->play();
        });
      },
      Qt::DirectConnection);
  connect(source_, &SerialLiveSource::state_changed, this, [first](int state, const QString&) {
    if (state == static_cast<int>(lms::LmsState::kStopped)) first->store(true);
  });
}

SerialLiveSession::~SerialLiveSession() {
  in_io_thread([src = source_] { src->stop(); });
  source_->deleteLater();  // in its own thread, when that thread finishes
  io_thread_->quit();
  io_thread_->wait();
}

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
  emit connecting(settings.port);
  if (worker_) {
    PipelineWorker* w = worker_;
    const QString name = QStringLiteral("live %1").arg(settings.port);
    worker_->post([w, name] { w->open_live(name); });
  }
  if (indicator_) indicator_->setVisible(true);
  if (connect_action_) connect_action_->setEnabled(false);
  if (disconnect_action_) disconnect_action_->setEnabled(true);
  QMetaObject::invokeMethod(
      source_, [src = source_, settings] { src->start(settings); }, Qt::QueuedConnection);
}

void SerialLiveSession::disconnect_scanner() {
  LiveStats s;
  in_io_thread([src = source_, &s] {
    src->stop();
    s = src->stats();
  });
  stats_ = s;
  if (connect_action_) connect_action_->setEnabled(true);
  if (disconnect_action_) disconnect_action_->setEnabled(false);
  if (indicator_) indicator_->set_stats(s);
}

bool SerialLiveSession::set_recording(bool on, const QString& path) {
  bool ok = false;
  QString error;
  if (!on) {
    in_io_thread([src = source_, &ok, &error] { ok = src->stop_recording(&error); });
    if (!ok) emit message(tr("Recording failed: %1").arg(error));
  } else {
    QString file = path;
    if (file.isEmpty()) {
      const QString suggested = QDir::home().filePath(
          QDateTime::currentDateTime().toString("'lms-'yyyyMMdd-HHmmss'.lms'"));
      file = QFileDialog::getSaveFileName(window_, tr("Record live session"), suggested,
                                          tr("Native LMS recordings (*.lms)"));
    }
    if (!file.isEmpty()) {
      in_io_thread([src = source_, &ok, &error, file] { ok = src->start_recording(file, &error); });
      if (!ok) emit message(tr("Cannot record: %1").arg(error));
    }
  }
  LiveStats s;
  in_io_thread([src = source_, &s] { s = src->stats(); });
  stats_ = s;
  if (indicator_) indicator_->set_stats(s);
  return ok;
}

}  // namespace parkmap::studio
