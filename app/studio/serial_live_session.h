#pragma once
// Glue between the studio window and a live scanner, so the window needs only a few lines:
// adds "Connect to scanner..." / "Disconnect scanner" actions to a menu and the live indicator
// (frames/s, CRC errors, reconnects, Record) to the status bar, runs the Connect dialog, and
// feeds every scan to the pipeline worker as a live log (PipelineWorker::open_live /
// push_record, queued into the worker's thread). The serial source runs in its own I/O thread
// so that a busy UI never delays reading the port (receive times stay accurate). The Record
// button asks for a file and records the session to the native log. Use from the GUI thread.
#include <QObject>
#include <QPointer>

#include "app/studio/serial_live_source.h"
#include "app/studio/serial_settings.h"

class QAction;
class QMenu;
class QStatusBar;
class QThread;
class QWidget;

namespace parkmap::studio {

class LiveIndicator;
class PipelineWorker;

class SerialLiveSession : public QObject {
  Q_OBJECT

 public:
  // `menu` and `status_bar` may be null (then no actions / no indicator are added).
  SerialLiveSession(QWidget* window, PipelineWorker* worker, QMenu* menu, QStatusBar* status_bar);
  ~SerialLiveSession() override;

  // Shows the Connect dialog and connects when accepted.
  void choose_and_connect();
  // Connects to `settings.port` (e.g. from --port) and starts feeding the worker.
  void connect_to(const SerialSettings& settings);
  void disconnect_scanner();
  // Starts or stops recording; an empty path asks with a file dialog.
  bool set_recording(bool on, const QString& path = {});

  // The latest statistics the source reported (updated four times a second).
  const LiveStats& stats() const { return stats_; }
  LiveIndicator* indicator() const { return indicator_; }
  const SerialSettings& last_settings() const { return settings_; }

 signals:
  // Progress and errors for the window's status bar.
  void message(QString text);
  // A connection to `port` starts (the worker has been told to open a live log): the window
  // clears what the previous log drew.
  void connecting(QString port);

 private:
  // Runs `f` in the I/O thread and waits for it.
  template <class F>
  void in_io_thread(F&& f);

  QWidget* window_;
  QPointer<PipelineWorker> worker_;
  QThread* io_thread_ = nullptr;
  SerialLiveSource* source_ = nullptr;  // lives in io_thread_
  LiveIndicator* indicator_ = nullptr;
  QAction* connect_action_ = nullptr;
  QAction* disconnect_action_ = nullptr;
  SerialSettings settings_;
  LiveStats stats_;
};

}  // namespace parkmap::studio
