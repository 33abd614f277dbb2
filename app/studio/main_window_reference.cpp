// MainWindow's reference map (issue 20 item 4; split from main_window.cpp to keep it short):
// File > Open reference map..., submitting the shown frame's map for comparison and showing
// the result. The comparison itself is ReferenceMap's, run by a ReferenceSession's thread.
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>

#include "app/studio/main_window.h"
#include "app/studio/reference_session.h"
#include "widgets/scene/diff_layers.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"

namespace parkmap::studio {

void MainWindow::choose_reference_map() {
  QSettings s;
  const QString path = QFileDialog::getOpenFileName(this, tr("Open reference map"),
                                                    s.value("files/last_reference_dir").toString(),
                                                    tr("Maps (map.json *.json);;All files (*)"));
  if (path.isEmpty()) return;
  if (open_reference_map(path) && persist_)
    s.setValue("files/last_reference_dir", QFileInfo(path).absolutePath());
}

bool MainWindow::open_reference_map(const QString& path, QString* error) {
  std::shared_ptr<const ReferenceMap> reference;
  try {
    // A map.json and a grid image of a car park: small enough to read on the GUI thread.
    reference = std::make_shared<const ReferenceMap>(ReferenceMap::load(path.toStdString()));
  } catch (const std::exception& e) {
    show_warning(tr("Open reference map"), QString::fromStdString(e.what()));
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  reference_.reset();  // the previous session's thread ends before the new one starts
  comparison_.reset();
  reference_map_ = reference_grid_ = nullptr;
  reference_name_ = QFileInfo(path).dir().dirName() + "/" + QFileInfo(path).fileName();
  const uint64_t serial = ++reference_serial_;
  reference_ = std::make_unique<ReferenceSession>(
      reference, [this, serial](std::shared_ptr<const ReferenceComparison> result, uint64_t) {
        // Back in the UI thread; dropped if the window is gone by then, or when another
        // reference map was opened since.
        QMetaObject::invokeMethod(this, [this, result, serial] {
          if (serial == reference_serial_) show_reference(result);
        });
      });
  LogTraits traits = traits_;
  traits.has_reference = true;
  apply_log_traits(traits);
  statusBar()->showMessage(tr("Reference map %1: %2 vehicles%3")
                               .arg(reference_name_)
                               .arg(reference->map().vehicles.size())
                               .arg(reference->grid() ? QString() : tr(", no grid.yaml beside it")),
                           10000);
  show_reference_stats();
  if (shown_) submit_reference(*shown_);
  return true;
}

bool MainWindow::reference_current() const {
  if (!reference_ || !shown_ || !shown_->pipeline || !shown_->pipeline->map) return true;
  return comparison_ && comparison_->map_b == shown_->pipeline->map.get();
}

void MainWindow::submit_reference(const StudioFrame& frame) {
  if (!reference_) return;
  if (!frame.pipeline || !frame.pipeline->map) {
    // A new log (or a re-run) before its first map: the last comparison was of another map.
    if (reference_map_ || comparison_) {
      reference_map_ = reference_grid_ = nullptr;
      comparison_.reset();
      scene_->set_layer_data(LayerId::kChanges, PolyBuilder().build());
      scene_->set_layer_data(LayerId::kBays, PolyBuilder().build());
      show_reference_stats();
    }
    return;
  }
  const Frame& f = *frame.pipeline;
  // A new merged map every few scans, the refined one and its grid on the last scan.
  if (f.map.get() == reference_map_ && f.grid.get() == reference_grid_) return;
  reference_map_ = f.map.get();
  reference_grid_ = f.grid.get();
  reference_->submit(f.map, f.grid);
}

void MainWindow::show_reference(std::shared_ptr<const ReferenceComparison> comparison) {
  // Closed since, or a comparison of the previous log's map arriving after a new log opened
  // (results of the same log may lag a map or two behind the frame while playing: shown).
  if (!reference_ || !reference_map_) return;
  comparison_ = std::move(comparison);
  PolyBuilder changes;
  if (comparison_->diff)
    add_changes(changes, *comparison_->diff, layer_info(LayerId::kChanges).z_m);
  scene_->set_layer_data(LayerId::kChanges, changes.build());
  PolyBuilder bays;
  if (comparison_->bays) add_bays(bays, *comparison_->bays, layer_info(LayerId::kBays).z_m);
  scene_->set_layer_data(LayerId::kBays, bays.build());
  show_reference_stats();
  emit reference_compared();
}

void MainWindow::show_reference_stats() {
  const ReferenceComparison* c = comparison_.get();
  QString state = reference_name_;
  if (reference_ && !reference_->reference().grid())
    state += tr("; no grid.yaml beside it: arrived reads unobserved");
  if (!c) {
    state += tr("; waiting for the current map");
  } else if (!c->diff) {
    state += tr("; no diff yet: %1").arg(QString::fromStdString(c->diff_error));
  } else if (!c->grid_b) {
    // The CLI's rule without B's grid: the studio has one only on the log's last scan.
    state += tr("; left shows once the current map has a grid (last scan): unobserved till then");
  }
  stats_->set_value(tr("Reference map"), state);
  if (!c) {
    stats_->set_value(tr("Changes"), QStringLiteral("-"));
    stats_->set_value(tr("Bays"), QStringLiteral("-"));
    return;
  }
  stats_->set_value(tr("Changes"), tr("unchanged %1  moved %2  left %3  arrived %4  unobserved %5")
                                       .arg(c->count(Change::kUnchanged))
                                       .arg(c->count(Change::kMoved))
                                       .arg(c->count(Change::kLeft))
                                       .arg(c->count(Change::kArrived))
                                       .arg(c->count(Change::kUnobserved)));
  stats_->set_value(tr("Bays"),
                    c->bays ? tr("free %1  occupied %2  unknown %3")
                                  .arg(c->bays_free)
                                  .arg(c->bays_occupied)
                                  .arg(c->bays_unknown)
                            : tr("none yet: %1").arg(QString::fromStdString(c->bays_error)));
}

}  // namespace parkmap::studio
