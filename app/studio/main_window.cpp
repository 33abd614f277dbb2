#include "app/studio/main_window.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "app/studio/pipeline_worker.h"
#include "app/studio/recent_files.h"
#include "app/studio/reference_session.h"
#include "app/studio/serial_live_session.h"
#include "app/studio/tune_dialog.h"
#include "widgets/histogram_view.h"
#include "widgets/histogram_volume_view.h"
#include "widgets/layer_panel.h"
#include "widgets/param_panel.h"
#include "widgets/playback_bar.h"
#include "widgets/scene/detection_layers.h"
#include "widgets/scene/slam_layers.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"

namespace parkmap::studio {

namespace {
// Redraw period: the display rate, independent of the worker's pace.
constexpr int kRedrawMs = 16;
}  // namespace

MainWindow::MainWindow(bool persist_settings, QWidget* parent)
    : QMainWindow(parent), persist_(persist_settings), mailbox_(std::make_shared<FrameMailbox>()) {
  setWindowTitle(QStringLiteral("parkmap-studio"));
  setAcceptDrops(true);
  setDockNestingEnabled(true);

  auto* central = new QWidget(this);
  auto* column = new QVBoxLayout(central);
  column->setContentsMargins(0, 0, 0, 0);
  column->setSpacing(0);
  scene_ = new SceneView(central);
  scene_->setObjectName("scene");
  playback_ = new PlaybackBar(central);
  playback_->setObjectName("playback");
  column->addWidget(scene_, 1);
  column->addWidget(playback_);
  setCentralWidget(central);

  measure_label_ = new QLabel(this);
  cursor_label_ = new QLabel(this);
  cursor_label_->setMinimumWidth(200);
  progress_ = new QProgressBar(this);
  progress_->setMaximumWidth(220);
  progress_->setVisible(false);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(measure_label_);
  statusBar()->addPermanentWidget(cursor_label_);
  connect(scene_, &VtkView::cursor_world_moved, this, &MainWindow::on_cursor);
  connect(scene_, &VtkView::world_clicked, this, [this](double x, double y, Qt::KeyboardModifiers) {
    if (measuring_) {
      measure_click({x, y});
    } else {
      inspect_vehicle_at({x, y});
    }
  });

  build_docks();
  connect_worker();

  redraw_timer_ = new QTimer(this);
  redraw_timer_->setInterval(kRedrawMs);
  connect(redraw_timer_, &QTimer::timeout, this, &MainWindow::redraw_if_newer);
  redraw_timer_->start();

  build_menus();
  build_shortcuts();
  live_ = new SerialLiveSession(this, worker_, live_menu_, statusBar());
  connect(live_, &SerialLiveSession::connecting, this, [this](const QString& port) {
    log_path_.clear();
    fit_pending_ = true;
    frame_scene_.reset();
    measure_.clear();
    statusBar()->showMessage(tr("Connecting to %1 ...").arg(port));
  });
  connect(live_, &SerialLiveSession::message, this,
          [this](const QString& text) { statusBar()->showMessage(text, 10000); });
  resize(1500, 950);
  if (persist_) {
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
  }
}

MainWindow::~MainWindow() {
  reference_.reset();  // joins the comparison thread, which posts to this window
  delete live_;  // stops the serial I/O thread while the worker and the status bar still exist
  live_ = nullptr;
  worker_->interrupt();
  thread_.quit();
  thread_.wait();
}

void MainWindow::build_docks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* w,
                     Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);  // saveState() keys
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  layers_ = new LayerPanel(scene_, this);
  // In a scroll area: the legend grows with the layers (14 with the tree layers) and must not
  // set the window's minimum height (screenshots are taken at a requested size).
  auto* layers_scroll = new QScrollArea(this);
  layers_scroll->setWidget(layers_);
  layers_scroll->setWidgetResizable(true);
  layers_scroll->setFrameShape(QFrame::NoFrame);
  // Enough of the legend to read at a glance when the statistics below grow (four plots with
  // a truth).
  layers_scroll->setMinimumHeight(90);
  QDockWidget* layers_dock =
      dock(tr("Layers"), "dock_layers", layers_scroll, Qt::LeftDockWidgetArea);
  stats_ = new StatsView(this);
  QDockWidget* stats_dock = dock(tr("Statistics"), "dock_stats", stats_, Qt::LeftDockWidgetArea);
  // The statistics (up to 17 read-outs and four plots) need more of the height than the legend,
  // which scrolls (a saved layout overrides this).
  resizeDocks({layers_dock, stats_dock}, {1, 4}, Qt::Vertical);
  params_ = new ParamPanel(this);
  params_->setMinimumWidth(360);
  dock(tr("Parameters"), "dock_params", params_, Qt::RightDockWidgetArea);
  histogram_tabs_ = new QTabWidget(this);
  histogram_ = new HistogramView(histogram_tabs_);
  volume_ = new HistogramVolumeView(histogram_tabs_);
  histogram_tabs_->addTab(histogram_, tr("Heat map"));
  histogram_tabs_->addTab(volume_, tr("3D volume"));
  histogram_tabs_->setMinimumHeight(300);
  dock(tr("Pose histogram"), "dock_histogram", histogram_tabs_, Qt::RightDockWidgetArea);
  connect(params_, &ParamPanel::params_changed, this,
          [this](const Params& p, ParamEffect effect, const QString&) {
            on_params_changed(p, effect);
          });
}

void MainWindow::show_histogram_tab(int index) { histogram_tabs_->setCurrentIndex(index); }

void MainWindow::connect_worker() {
  // The worker and its thread: everything the worker does runs there.
  worker_ = new PipelineWorker(mailbox_);
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_.setObjectName("pipeline");
  thread_.start();
  connect(worker_, &PipelineWorker::log_opened, this, &MainWindow::on_log_opened);
  connect(worker_, &PipelineWorker::failed, this, [this](const QString& msg) {
    statusBar()->showMessage(msg);
    emit failed(msg);
  });
  connect(worker_, &PipelineWorker::playing_changed, playback_, &PlaybackBar::set_playing);
  connect(worker_, &PipelineWorker::truth_loaded, this, [this](const QString& name, int vehicles) {
    statusBar()->showMessage(
        tr("Truth %1: %2 vehicles; scores in the statistics panel").arg(name).arg(vehicles), 10000);
    emit truth_loaded(name, vehicles);
  });
  connect(worker_, &PipelineWorker::truth_failed, this,
          [this](const QString& msg) { show_warning(tr("Open truth"), msg); });
  connect(worker_, &PipelineWorker::log_loading, this, [this](const QString& name) {
    statusBar()->showMessage(tr("Reading %1 ...").arg(name));
  });
  connect(worker_, &PipelineWorker::progress, this, [this](int done, int total) {
    progress_->setVisible(done < total);
    progress_->setRange(0, std::max(1, total));
    progress_->setValue(done);
  });
  connect(playback_, &PlaybackBar::play_requested, this, &MainWindow::play);
  connect(playback_, &PlaybackBar::pause_requested, this, &MainWindow::pause);
  connect(playback_, &PlaybackBar::seek_requested, this, &MainWindow::seek);
  connect(playback_, &PlaybackBar::step_requested, this, [this](int d) {
    worker_->interrupt();
    worker_->post([w = worker_, d] { w->step(d); });
  });
  connect(playback_, &PlaybackBar::speed_changed, this,
          [this](double s) { worker_->post([w = worker_, s] { w->set_speed(s); }); });
  connect(playback_, &PlaybackBar::loop_changed, this,
          [this](bool loop) { worker_->post([w = worker_, loop] { w->set_loop(loop); }); });
}

void MainWindow::on_params_changed(const Params& params, ParamEffect effect) {
  worker_->interrupt();  // a re-run in progress is superseded
  worker_->post([w = worker_, params, effect] { w->set_params(params, effect); });
}

bool MainWindow::load_params(const QString& path, QString* error) {
  if (!params_->load_preset(path, error)) return false;
  if (persist_) QSettings().setValue("files/last_params", path);
  return true;
}

void MainWindow::open_log(const QString& path) {
  log_path_ = path;
  fit_pending_ = true;
  frame_scene_.reset();
  measure_.clear();
  worker_->interrupt();
  worker_->post([w = worker_, path] { w->open_log(path); });
  if (persist_) {
    QSettings s;
    s.setValue("files/last_log", path);
    s.setValue("files/last_log_dir", QFileInfo(path).absolutePath());
  }
}

void MainWindow::open_truth(const QString& path) {
  worker_->interrupt();
  worker_->post([w = worker_, path] { w->load_truth(path); });
}

void MainWindow::connect_live(const SerialSettings& settings) { live_->connect_to(settings); }

void MainWindow::export_state(const StateExportRequest& request) {
  last_export_ = request;
  statusBar()->showMessage(tr("Exporting to %1 ...").arg(request.dir));
  worker_->post([this, w = worker_, request] {
    const StateExportResult result = w->export_state(request);
    // Back in the UI thread; dropped if the window is gone by then.
    QMetaObject::invokeMethod(this, [this, result] {
      statusBar()->showMessage(result.summary(), 15000);
      if (!result.ok()) show_warning(tr("Export"), result.errors.join("\n"));
      emit exported(result);
    });
  });
}

void MainWindow::show_warning(const QString& title, const QString& text) {
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::seek(int index) {
  worker_->interrupt();
  worker_->post([w = worker_, index] { w->seek(index); });
}

void MainWindow::play() {
  worker_->post([w = worker_] { w->play(); });
}

void MainWindow::pause() {
  worker_->interrupt();
  worker_->post([w = worker_] { w->pause(); });
}

void MainWindow::apply_layers(const std::vector<LayerId>& visible) {
  for (const auto& info : layer_infos()) {
    scene_->set_layer_visible(info.id,
                              std::find(visible.begin(), visible.end(), info.id) != visible.end());
  }
}

void MainWindow::on_log_opened(const QString& name, int scans, double duration_s,
                               const QString& summary) {
  setWindowTitle(QStringLiteral("%1 - parkmap-studio").arg(name));
  if (persist_ && !log_path_.isEmpty()) {
    QSettings s;
    RecentFiles(s).add(log_path_);
  }
  statusBar()->showMessage(tr("%1: %2").arg(name, summary), 10000);
  playback_->set_range(scans, 0.0, duration_s);
  shown_scan_count_ = scans;
  emit log_opened(name, scans);
}

bool MainWindow::redraw_if_newer() {
  auto [frame, seq] = mailbox_->latest();
  if (!frame || seq == shown_sequence_) return false;
  shown_sequence_ = seq;
  shown_ = frame;
  show_frame(*frame);
  emit frame_shown(frame->index);
  return true;
}

void MainWindow::show_frame(const StudioFrame& frame) {
  const LogTraits traits{frame.landmarks, frame.gps && !frame.gps->empty(), frame.truth != nullptr,
                         reference_ != nullptr};
  if (!traits_applied_ || traits != traits_) apply_log_traits(traits);
  frame_scene_.show(*scene_, frame);
  submit_reference(frame);
  if (fit_pending_) {
    fit_to_frame();
    fit_pending_ = false;
  }
  if (frame.scan_count != shown_scan_count_) {  // a live log that grew
    shown_scan_count_ = frame.scan_count;
    playback_->set_range(frame.scan_count, 0.0, frame.t_end_s - frame.t0_s);
  }
  playback_->set_position(frame.index, frame.t_s - frame.t0_s);
  frame_marks_.show(*playback_, frame);
  if (frame.detection) {
    std::vector<PeakMarker> peaks;
    for (const auto& h : frame.detection->hypotheses)
      peaks.push_back({h.box.pose.translation(), h.accepted});
    histogram_->set_histogram(frame.detection->histogram, std::move(peaks));
    volume_->set_histogram(frame.detection->histogram);
  }
  // The statistics panel at a few Hz while playing: its labels and plots repaint the window.
  if (!playback_->playing() || !stats_clock_.isValid() || stats_clock_.elapsed() > 150) {
    stats_clock_.start();
    frame_stats_.show(*stats_, frame);
  }
}

void MainWindow::apply_log_traits(const LogTraits& traits) {
  traits_ = traits;
  traits_applied_ = true;
  for (const auto& info : layer_infos()) {
    const QString why = layer_inapplicable_reason(info.id, traits);
    scene_->set_layer_applicable(info.id, why.isEmpty());
    layers_->set_applicable(info.id, why);
    if (QAction* a = layer_action(info.id)) {
      a->setEnabled(why.isEmpty());
      a->setToolTip(why);
    }
  }
  params_->set_inapplicable(inapplicable_params(traits.landmarks));
  update_tune_actions();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // A running tune stops (its thread is joined when the dialog, a child, is destroyed).
  if (tune_dialog_) tune_dialog_->session()->cancel();
  if (persist_) {
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
  }
  QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile()) return;
  const QString path = urls.front().toLocalFile();
  // A dropped .json is a parameter preset; anything else a log.
  if (path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive)) {
    QString error;
    if (!load_params(path, &error)) statusBar()->showMessage(error);
  } else {
    open_log(path);
  }
  event->acceptProposedAction();
}

}  // namespace parkmap::studio
