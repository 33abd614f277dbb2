#pragma once
// Glue between the studio window and a live scanner, so the window needs only a few lines:
// adds "Connect to scanner..." / "Disconnect scanner" actions to a menu and the live indicator
// (frames/s, CRC errors, reconnects, Record) to the status bar, runs the Connect dialog, and
// feeds every scan to the pipeline worker as a live log (PipelineWorker::open_live /
// push_record, queued into the worker's thread). The Record button asks for a file and
// records the session to the native log. GUI thread only.
#include <QObject>
#include <QPointer>

#include "app/studio/serial_settings.h"

class QAction;
class QMenu;
class QStatusBar;
class QWidget;

namespace parkmap::studio {

class LiveIndicator;
class PipelineWorker;
class SerialLiveSource;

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

  SerialLiveSource* source() const { return source_; }
  LiveIndicator* indicator() const { return indicator_; }
  const SerialSettings& last_settings() const { return settings_; }

 signals:
  // Progress and errors for the window's status bar.
  void message(QString text);

 private:
  QWidget* window_;
  QPointer<PipelineWorker> worker_;
  SerialLiveSource* source_ = nullptr;
  LiveIndicator* indicator_ = nullptr;
  QAction* connect_action_ = nullptr;
  QAction* disconnect_action_ = nullptr;
  SerialSettings settings_;
  bool first_scan_ = true;
};

}  // namespace parkmap::studio
