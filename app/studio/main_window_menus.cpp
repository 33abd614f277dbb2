// MainWindow's menus and keyboard shortcuts (split from main_window.cpp to keep it short).
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QSettings>
#include <QShortcut>
#include <QStatusBar>

#include <QFileInfo>

#include "app/studio/export_dialog.h"
#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/recent_files.h"
#include "app/studio/shortcuts_dialog.h"
#include "widgets/param_panel.h"
#include "widgets/playback_bar.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {

void MainWindow::build_menus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open log..."), QKeySequence::Open, this, [this] {
    QSettings s;
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open log"), s.value("files/last_log_dir").toString(),
                                     tr("Logs (*.log *.gz *.zip *.txt *.pklog);;All files (*)"));
    if (!path.isEmpty()) open_log(path);
  });
  file->addAction(tr("Open &truth..."), this, [this] {
    QSettings s;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open truth"), s.value("files/last_log_dir").toString(),
        tr("Truth (*.truth.json *.json);;All files (*)"));
    if (!path.isEmpty()) open_truth(path);
  });
  file->addAction(tr("Open reference &map..."), this, &MainWindow::choose_reference_map);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::fill_recent_menu);
  file->addSeparator();
  file->addAction(tr("&Load parameters..."), this, [this] {
    QSettings s;
    const QString path = QFileDialog::getOpenFileName(this, tr("Load parameters"),
                                                      s.value("files/last_params").toString(),
                                                      tr("Parameters (*.json);;All files (*)"));
    QString error;
    if (!path.isEmpty() && !load_params(path, &error)) show_warning(tr("Load parameters"), error);
  });
  file->addSeparator();
  file->addAction(tr("&Export map..."), QKeySequence(Qt::CTRL | Qt::Key_E), this,
                  &MainWindow::show_export_dialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  // Live > Connect to scanner... / Disconnect scanner: added by the SerialLiveSession.
  live_menu_ = menuBar()->addMenu(tr("&Live"));

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Fit to scan"), QKeySequence(Qt::Key_F), this, &MainWindow::fit_to_frame);
  view->addAction(tr("Fit to &map"), QKeySequence(Qt::SHIFT | Qt::Key_F), this,
                  &MainWindow::fit_to_map);
  auto* mode3d = view->addAction(tr("&3D camera"));
  mode3d->setCheckable(true);
  connect(mode3d, &QAction::toggled, this, [this](bool on) {
    scene_->set_camera_mode(on ? VtkView::CameraMode::kOrbit3D : VtkView::CameraMode::kTopDown2D);
  });
  QMenu* layers = view->addMenu(tr("&Layers"));
  layers->setToolTipsVisible(true);  // a disabled layer says why it does not apply
  for (const auto& info : layer_infos()) {
    auto* a = layers->addAction(
        QString::fromUtf8(info.label.data(), static_cast<int>(info.label.size())));
    layer_actions_[static_cast<size_t>(info.id)] = a;
    a->setCheckable(true);
    a->setChecked(scene_->layer_visible(info.id));
    const LayerId id = info.id;
    connect(a, &QAction::toggled, this, [this, id](bool on) { scene_->set_layer_visible(id, on); });
    connect(scene_, &SceneView::layer_visibility_changed, a, [a, id](LayerId changed, bool on) {
      if (changed == id) a->setChecked(on);
    });
  }
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  measure_action_ = tools->addAction(tr("&Measure distance and bearing"));
  measure_action_->setShortcut(QKeySequence(Qt::Key_M));
  measure_action_->setCheckable(true);
  connect(measure_action_, &QAction::toggled, this, &MainWindow::set_measuring);
  build_tune_actions(tools);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard shortcuts"), QKeySequence::HelpContents, this,
                  &MainWindow::show_shortcuts);
}

void MainWindow::fill_recent_menu() {
  recent_menu_->clear();
  QSettings s;
  RecentFiles recent(s);
  const QStringList dropped = recent.drop_missing();
  if (!dropped.isEmpty()) {
    statusBar()->showMessage(
        tr("Removed from the recent files (not found): %1").arg(dropped.join(QStringLiteral(", "))),
        15000);
  }
  const QStringList paths = recent.paths();
  if (paths.isEmpty()) recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  for (int i = 0; i < paths.size(); ++i) {
    const QString path = paths[i];
    const QFileInfo info(path);
    auto* a = recent_menu_->addAction(
        QStringLiteral("&%1 %2  (%3)").arg(i + 1).arg(info.fileName(), info.absolutePath()), this,
        [this, path] { open_log(path); });
    a->setData(path);
  }
  if (paths.isEmpty()) return;
  recent_menu_->addSeparator();
  recent_menu_->addAction(tr("Clear the list"), this, [] {
    QSettings settings;
    RecentFiles(settings).clear();
  });
}

void MainWindow::show_shortcuts() {
  auto* dialog = new ShortcutsDialog(window_shortcuts(*this), this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->open();  // not modal: does not block tests or headless runs
}

void MainWindow::show_export_dialog() {
  ExportDialog dialog(this);
  StateExportRequest r = last_export_;
  QSettings s;
  if (r.dir.isEmpty()) r.dir = s.value("files/last_export_dir").toString();
  dialog.set_request(r);
  if (dialog.exec() != QDialog::Accepted) return;
  r = dialog.request();
  if (persist_) s.setValue("files/last_export_dir", r.dir);
  export_state(r);
}

void MainWindow::build_shortcuts() {
  auto add = [this](QKeySequence key, const QString& what, auto fn) {
    auto* sc = new QShortcut(key, this);
    sc->setContext(Qt::WindowShortcut);
    sc->setProperty(kShortcutDescription, what);  // listed by Help > Keyboard shortcuts
    connect(sc, &QShortcut::activated, this, fn);
  };
  add(QKeySequence(Qt::Key_Space), tr("Play / pause"),
      [this] { playback_->playing() ? pause() : play(); });
  add(QKeySequence(Qt::Key_Right), tr("Next scan"), [this] { emit playback_->step_requested(1); });
  add(QKeySequence(Qt::Key_Left), tr("Previous scan"),
      [this] { emit playback_->step_requested(-1); });
  add(QKeySequence(Qt::SHIFT | Qt::Key_Right), tr("10 scans forward"),
      [this] { emit playback_->step_requested(10); });
  add(QKeySequence(Qt::SHIFT | Qt::Key_Left), tr("10 scans back"),
      [this] { emit playback_->step_requested(-10); });
}

}  // namespace parkmap::studio
