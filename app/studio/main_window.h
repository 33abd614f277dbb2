#pragma once
// The studio's main window: the scene view in the centre, the playback bar below, menus and
// the status bar. Thin: it wires the worker (PipelineWorker on its own thread), the mailbox
// and the views; logic lives in those classes. GUI thread only.
#include <QMainWindow>
#include <QThread>
#include <memory>

#include "app/studio/frame_mailbox.h"
#include "app/studio/frame_scene.h"
#include "app/studio/studio_options.h"

class QLabel;
class QTimer;

namespace parkmap {
class PlaybackBar;
class SceneView;
}  // namespace parkmap

namespace parkmap::studio {

class PipelineWorker;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `persist_settings`: restore and save layout and last files (off for headless runs).
  explicit MainWindow(bool persist_settings = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  SceneView* scene_view() const { return scene_; }
  PlaybackBar* playback_bar() const { return playback_; }
  PipelineWorker* worker() const { return worker_; }

  void open_log(const QString& path);
  void seek(int index);
  void play();
  void pause();
  void apply_layers(const std::vector<LayerId>& visible);
  // Frames the next frame shown (as after opening a log).
  void request_fit() { fit_pending_ = true; }

  // Draws the newest published frame if it is newer than the one shown (the redraw timer calls
  // this at display rate). Returns whether it drew.
  bool redraw_if_newer();
  // The frame on screen (null before the first).
  std::shared_ptr<const StudioFrame> shown_frame() const { return shown_; }

 signals:
  void frame_shown(int index);
  void log_opened(QString name, int scans);
  void failed(QString message);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void build_menus();
  void build_shortcuts();
  void on_log_opened(const QString& name, int scans, double duration_s, const QString& summary);
  void fit_to_frame();

  bool persist_;
  std::shared_ptr<FrameMailbox> mailbox_;
  QThread thread_;
  PipelineWorker* worker_ = nullptr;
  SceneView* scene_ = nullptr;
  PlaybackBar* playback_ = nullptr;
  QLabel* cursor_label_ = nullptr;
  QLabel* frame_label_ = nullptr;
  QTimer* redraw_timer_ = nullptr;
  FrameScene frame_scene_;
  std::shared_ptr<const StudioFrame> shown_;
  uint64_t shown_sequence_ = 0;
  int shown_scan_count_ = -1;
  bool fit_pending_ = true;
  QString log_path_;
};

}  // namespace parkmap::studio
