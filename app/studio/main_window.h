#pragma once
// The studio's main window: the scene view in the centre with the playback bar below; docks
// for layers/legend, parameters, the pose histogram (heat map and 3D volume) and statistics;
// menus, shortcuts and the status bar (cursor world coordinates, measure read-out, progress).
// Thin: it wires the worker (PipelineWorker on its own thread), the mailbox and the views;
// the logic lives in those classes. GUI thread only.
#include <QElapsedTimer>
#include <QMainWindow>
#include <QThread>
#include <array>
#include <memory>

#include "app/studio/frame_mailbox.h"
#include "app/studio/frame_marks.h"
#include "app/studio/frame_scene.h"
#include "app/studio/frame_stats.h"
#include "app/studio/log_applicability.h"
#include "app/studio/params_undo.h"
#include "app/studio/serial_settings.h"
#include "app/studio/state_export.h"
#include "app/studio/studio_options.h"
#include "widgets/measure_tool.h"
#include "widgets/param_model.h"

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QProgressBar;
class QTabWidget;
class QTimer;

namespace parkmap {
class HistogramView;
class HistogramVolumeView;
class LayerPanel;
class ParamPanel;
class PlaybackBar;
class SceneView;
class StatsView;
}  // namespace parkmap

namespace parkmap::studio {

class PipelineWorker;
class ReferenceSession;
class SerialLiveSession;
class TuneDialog;
class VehiclePanel;
struct ReferenceComparison;
struct TuneRequest;
struct VehicleInspection;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // `persist_settings`: restore and save layout and last files (off for headless runs).
  explicit MainWindow(bool persist_settings = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  SceneView* scene_view() const { return scene_; }
  PlaybackBar* playback_bar() const { return playback_; }
  ParamPanel* param_panel() const { return params_; }
  HistogramView* histogram_view() const { return histogram_; }
  HistogramVolumeView* histogram_volume_view() const { return volume_; }
  StatsView* stats_view() const { return stats_; }
  PipelineWorker* worker() const { return worker_; }
  // The live scanner session (Live menu, live indicator and Record button in the status bar).
  SerialLiveSession* live_session() const { return live_; }
  // Shows one of the histogram tabs: 0 = heat map, 1 = 3D volume.
  void show_histogram_tab(int index);

  void open_log(const QString& path);
  // Scores the log against a truth file (File > Open truth; NAME.truth.json beside NAME.log is
  // loaded with the log): matched/false/missed boxes in the truth layer, scores in the
  // statistics panel.
  void open_truth(const QString& path);
  void seek(int index);
  void play();
  void pause();
  void apply_layers(const std::vector<LayerId>& visible);
  // Loads a params preset (JSON) into the panel and the worker; false with `error` on failure.
  bool load_params(const QString& path, QString* error);
  // Goes live with a scanner (as Live > Connect... does): the view is cleared and follows the
  // newest scan; laser-only motion unless settings.odometry_udp_port is set.
  void connect_live(const SerialSettings& settings);
  // Writes the current state (map, trajectory, optionally scan points) in the worker's thread;
  // exported() reports the result, a failure also in a message box (not modal).
  void export_state(const StateExportRequest& request);
  // File > Export...: the export dialog, then export_state().
  void show_export_dialog();
  // A non-modal warning box (does not block headless runs or tests).
  void show_warning(const QString& title, const QString& text);
  // Frames the next frame shown (as after opening a log).
  void request_fit() { fit_pending_ = true; }
  void fit_to_frame();
  // Frames everything shown since the log was opened (the map, the trajectory, the scans).
  void fit_to_map();

  // The measure tool: while active, clicks in the scene measure.
  void set_measuring(bool on);
  const MeasureTool& measure_tool() const { return measure_; }
  void measure_click(const Eigen::Vector2d& world);

  // Draws the newest published frame if it is newer than the one shown (the redraw timer calls
  // this at display rate). Returns whether it drew.
  bool redraw_if_newer();
  // The frame on screen (null before the first).
  std::shared_ptr<const StudioFrame> shown_frame() const { return shown_; }

  // Clicking a map vehicle (main_window_vehicle.cpp, issue 19 item 4): the Vehicle dock shows
  // its contact-sheet tile from the log's scans placed along the map's trajectory and the scans
  // that saw it (click one to seek there). Picks the map vehicle of the frame on screen at
  // `world` (the map layer drawn); false when there is none. The dock fills asynchronously (the
  // log belongs to the worker's thread): vehicle_inspected() then.
  bool inspect_vehicle_at(const Eigen::Vector2d& world);
  VehiclePanel* vehicle_panel() const { return vehicle_panel_; }  // null before the first click

  // File > Open reference map... (main_window_reference.cpp, issue 20 item 4): an earlier
  // visit's map.json (with its grid.yaml beside it) compared with the current map whenever the
  // frame on screen carries a new one, off the GUI thread (reference_session.h): the changes
  // and bays layers and the counts in the statistics panel. False with a warning box when the
  // file does not load (`error`, when given, says why). reference_compared() when a comparison
  // is shown.
  bool open_reference_map(const QString& path, QString* error = nullptr);
  // The comparison shown (null before the first, or without a reference map).
  std::shared_ptr<const ReferenceComparison> reference_comparison() const { return comparison_; }
  // Whether the comparison shown is of the frame on screen's map (true without a reference
  // map or a map): what a headless screenshot waits for.
  bool reference_current() const;

  LayerPanel* layer_panel() const { return layers_; }
  // View > Layers' action of a layer (disabled, with a tooltip, when it does not apply).
  QAction* layer_action(LayerId id) const { return layer_actions_[static_cast<size_t>(id)]; }
  // What the shown log holds; its layers and parameters that do not apply are hidden or
  // disabled (log_applicability.h). Applied when a frame of another kind of log is shown.
  const LogTraits& log_traits() const { return traits_; }
  void apply_log_traits(const LogTraits& traits);
  // File > Open recent (filled from QSettings when it opens; fill_recent_menu() does it now).
  QMenu* recent_menu() const { return recent_menu_; }
  void fill_recent_menu();
  // Help > Keyboard shortcuts: a non-modal dialog listing them (shortcuts_dialog.h).
  void show_shortcuts();

  // Tools > Tune... (main_window_tune.cpp): the non-modal tune dialog (created on first use);
  // the action is disabled, its tooltip saying why, while no truth is loaded.
  TuneDialog* show_tune_dialog();
  TuneDialog* tune_dialog() const { return tune_dialog_; }
  QAction* tune_action() const { return tune_action_; }
  QAction* undo_tune_action() const { return undo_tune_action_; }
  // Starts the dialog's search on copies of the open log and truth (taken in the worker's
  // thread) from the parameters panel's values.
  void start_tune(const TuneRequest& request);
  // Apply: the panel takes `params` (the pipeline re-runs); the params it had are kept for
  // undo_tuned_params(), which restores them (one step per apply).
  void apply_tuned_params(const Params& params);
  void undo_tuned_params();

 signals:
  void frame_shown(int index);
  void log_opened(QString name, int scans);
  void truth_loaded(QString name, int vehicles);
  void failed(QString message);
  void exported(const StateExportResult& result);
  void vehicle_inspected(int id);
  void reference_compared();

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void build_docks();
  void build_menus();                     // main_window_menus.cpp
  void build_tune_actions(QMenu* tools);  // main_window_tune.cpp
  void update_tune_actions();
  void show_vehicle(const VehicleInspection& inspection);  // main_window_vehicle.cpp
  // main_window_reference.cpp: queues the shown frame's map when it is new; shows a result.
  void choose_reference_map();  // File > Open reference map...: a file dialog
  void submit_reference(const StudioFrame& frame);
  void show_reference(std::shared_ptr<const ReferenceComparison> comparison);
  void show_reference_stats();
  QString localised_text() const;  // the "Localised" line: the shown frame's tracking
  void build_shortcuts();
  void connect_worker();
  void on_log_opened(const QString& name, int scans, double duration_s, const QString& summary);
  void on_params_changed(const Params& params, ParamEffect effect);
  void on_cursor(double x, double y);
  void show_frame(const StudioFrame& frame);

  bool persist_;
  std::shared_ptr<FrameMailbox> mailbox_;
  QThread thread_;
  PipelineWorker* worker_ = nullptr;
  SceneView* scene_ = nullptr;
  PlaybackBar* playback_ = nullptr;
  ParamPanel* params_ = nullptr;
  LayerPanel* layers_ = nullptr;
  HistogramView* histogram_ = nullptr;
  HistogramVolumeView* volume_ = nullptr;
  QTabWidget* histogram_tabs_ = nullptr;
  StatsView* stats_ = nullptr;
  QLabel* cursor_label_ = nullptr;
  QLabel* measure_label_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QAction* measure_action_ = nullptr;
  QTimer* redraw_timer_ = nullptr;
  QMenu* live_menu_ = nullptr;                         // built by build_menus()
  QMenu* recent_menu_ = nullptr;                       // built by build_menus()
  std::array<QAction*, kLayerCount> layer_actions_{};  // built by build_menus()
  QAction* tune_action_ = nullptr;                     // built by build_tune_actions()
  QAction* undo_tune_action_ = nullptr;                // built by build_tune_actions()
  TuneDialog* tune_dialog_ = nullptr;      // a child: its search stops when the window goes
  VehiclePanel* vehicle_panel_ = nullptr;  // in vehicle_dock_, made on the first inspection
  QDockWidget* vehicle_dock_ = nullptr;
  ParamsUndo params_undo_;
  LogTraits traits_;
  bool traits_applied_ = false;
  SerialLiveSession* live_ = nullptr;  // destroyed before the worker
  StateExportRequest last_export_;     // the export dialog's last choices
  FrameScene frame_scene_;
  FrameStats frame_stats_;
  FrameMarks frame_marks_;
  MeasureTool measure_;
  bool measuring_ = false;
  std::shared_ptr<const StudioFrame> shown_;
  uint64_t shown_sequence_ = 0;
  int shown_scan_count_ = -1;
  bool fit_pending_ = true;
  QElapsedTimer stats_clock_;
  QString log_path_;
  std::unique_ptr<ReferenceSession> reference_;
  std::shared_ptr<const ReferenceComparison> comparison_;
  QString reference_name_;
  const void* reference_map_ = nullptr;   // the map submitted last (identity only)
  const void* reference_grid_ = nullptr;  // ... its grid
  uint64_t reference_serial_ = 0;         // reference maps opened (stale results are dropped)
  int reference_used_ = -1;  // the tracking's used matches when the map was submitted last
};

}  // namespace parkmap::studio
