#include "app/studio/main_window.h"

#include <QCloseEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QShortcut>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include "app/studio/pipeline_worker.h"
#include "widgets/playback_bar.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {

namespace {
// Redraw period: the display rate, independent of the worker's pace.
constexpr int kRedrawMs = 16;
}  // namespace

MainWindow::MainWindow(bool persist_settings, QWidget* parent)
    : QMainWindow(parent), persist_(persist_settings), mailbox_(std::make_shared<FrameMailbox>()) {
  setWindowTitle(QStringLiteral("parkmap-studio"));
  setAcceptDrops(true);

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

  frame_label_ = new QLabel(this);
  cursor_label_ = new QLabel(this);
  cursor_label_->setMinimumWidth(220);
  statusBar()->addWidget(frame_label_, 1);
  statusBar()->addPermanentWidget(cursor_label_);
  connect(scene_, &VtkView::cursor_world_moved, this, [this](double x, double y) {
    cursor_label_->setText(tr("x %1 m  y %2 m").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2));
  });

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
  connect(worker_, &PipelineWorker::log_loading, this, [this](const QString& name) {
    statusBar()->showMessage(tr("Reading %1 ...").arg(name));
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

  redraw_timer_ = new QTimer(this);
  redraw_timer_->setInterval(kRedrawMs);
  connect(redraw_timer_, &QTimer::timeout, this, &MainWindow::redraw_if_newer);
  redraw_timer_->start();

  build_menus();
  build_shortcuts();
  resize(1400, 900);
  if (persist_) {
    QSettings s;
    restoreGeometry(s.value("window/geometry").toByteArray());
    restoreState(s.value("window/state").toByteArray());
  }
}

MainWindow::~MainWindow() {
  worker_->interrupt();
  thread_.quit();
  thread_.wait();
}

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open log..."), QKeySequence::Open, this, [this] {
    QSettings s;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open log"), s.value("files/last_log_dir").toString(),
                                     tr("Logs (*.log *.gz *.zip *.txt *.pklog);;All files (*)"));
    if (!path.isEmpty()) open_log(path);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Fit to scan"), QKeySequence(Qt::Key_F), this, &MainWindow::fit_to_frame);
  auto* mode3d = view->addAction(tr("&3D camera"));
  mode3d->setCheckable(true);
  connect(mode3d, &QAction::toggled, this, [this](bool on) {
    scene_->set_camera_mode(on ? VtkView::CameraMode::kOrbit3D : VtkView::CameraMode::kTopDown2D);
  });
  QMenu* layers = view->addMenu(tr("&Layers"));
  for (const auto& info : layer_infos()) {
    auto* a = layers->addAction(
        QString::fromUtf8(info.label.data(), static_cast<int>(info.label.size())));
    a->setCheckable(true);
    a->setChecked(scene_->layer_visible(info.id));
    const LayerId id = info.id;
    connect(a, &QAction::toggled, this, [this, id](bool on) { scene_->set_layer_visible(id, on); });
    connect(scene_, &SceneView::layer_visibility_changed, a, [a, id](LayerId changed, bool on) {
      if (changed == id) a->setChecked(on);
    });
  }
}

void MainWindow::build_shortcuts() {
  auto add = [this](QKeySequence key, auto fn) {
    auto* sc = new QShortcut(key, this);
    sc->setContext(Qt::WindowShortcut);
    connect(sc, &QShortcut::activated, this, fn);
  };
  add(QKeySequence(Qt::Key_Space), [this] { playback_->playing() ? pause() : play(); });
  add(QKeySequence(Qt::Key_Right), [this] { emit playback_->step_requested(1); });
  add(QKeySequence(Qt::Key_Left), [this] { emit playback_->step_requested(-1); });
  add(QKeySequence(Qt::SHIFT | Qt::Key_Right), [this] { emit playback_->step_requested(10); });
  add(QKeySequence(Qt::SHIFT | Qt::Key_Left), [this] { emit playback_->step_requested(-10); });
}

void MainWindow::open_log(const QString& path) {
  log_path_ = path;
  fit_pending_ = true;
  frame_scene_.reset();
  worker_->interrupt();
  worker_->post([w = worker_, path] { w->open_log(path); });
  if (persist_) {
    QSettings s;
    s.setValue("files/last_log", path);
    s.setValue("files/last_log_dir", QFileInfo(path).absolutePath());
  }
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
  frame_scene_.show(*scene_, *frame);
  if (fit_pending_) {
    fit_to_frame();
    fit_pending_ = false;
  }
  if (frame->scan_count != shown_scan_count_) {  // a new log, or a live log that grew
    shown_scan_count_ = frame->scan_count;
    playback_->set_range(frame->scan_count, 0.0, frame->t_end_s - frame->t0_s);
  }
  playback_->set_position(frame->index, frame->t_s - frame->t0_s);
  frame_label_->setText(
      tr("scan %1  t = %2 s").arg(frame->index).arg(frame->t_s - frame->t0_s, 0, 'f', 2));
  emit frame_shown(frame->index);
  return true;
}

void MainWindow::fit_to_frame() {
  if (!shown_) return;
  Eigen::Vector2d lo, hi;
  scan_bounds(*shown_, lo, hi);
  scene_->fit_world_rect(lo, hi, 0.05);
}

void MainWindow::closeEvent(QCloseEvent* event) {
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
  if (!urls.isEmpty() && urls.front().isLocalFile()) {
    open_log(urls.front().toLocalFile());
    event->acceptProposedAction();
  }
}

}  // namespace parkmap::studio
