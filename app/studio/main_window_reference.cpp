// MainWindow's reference map (issue 20 item 4; split from main_window.cpp to keep it short):
// File > Open reference map..., submitting the shown frame's map for comparison and showing
// the result. The comparison itself is ReferenceMap's, run by a ReferenceSession's thread.
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>
#include <cmath>

#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/reference_session.h"
#include "widgets/scene/diff_layers.h"
#include "widgets/scene_view.h"
#include "widgets/stats_view.h"

namespace parkmap::studio {

namespace {
// Steps with a scan since the last match the tracker used after which the panel warns: the
// transform is then dead reckoning from the last fix (a few metres of driving at the default
// update distance).
constexpr int kLostSteps = 10;
}  // namespace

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
  reference_used_ = -1;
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
  // The worker tracks the run in the reference's structure from now on (a re-run to the scan on
  // screen); without a structure it stops tracking and the maps are compared as they are.
  worker_->post([w = worker_, points = reference->structure()] { w->set_reference(points); });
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
  stats_->set_value(tr("Localised"), localised_text());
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
  // The live merge is in the run's frame: moved into the reference's by the tracking's
  // transforms. The refined map of the last scan (map_trajectory) of a tracked run is already
  // in the reference's frame (the refinement localised it, as `parkmap run --map`).
  SharedPath moved_along;
  if (f.saved_tracking && !frame.map_trajectory) moved_along = f.saved_transforms;
  const int used = f.saved_tracking ? f.saved_tracking->used : -1;
  // A new merged map every few scans, the refined one and its grid on the last scan, and a new
  // transform with each match the tracker used.
  if (f.map.get() == reference_map_ && f.grid.get() == reference_grid_ && used == reference_used_)
    return;
  reference_map_ = f.map.get();
  reference_grid_ = f.grid.get();
  reference_used_ = used;
  reference_->submit(f.map, f.grid, std::move(moved_along));
}

void MainWindow::show_reference(std::shared_ptr<const ReferenceComparison> comparison) {
  // Closed since, or a comparison of the previous log's map arriving after a new log opened
  // (results of the same log may lag a map or two behind the frame while playing: shown).
  if (!reference_ || !reference_map_) return;
  comparison_ = std::move(comparison);
  // The scene draws the live run in its own frame: the reference's layers are moved back into
  // it by the inverse of the latest transform, so they line up with the scan and the vehicles
  // around the robot now (the map's older parts carry their older drift).
  const Pose2 to_scene = comparison_->moved_by ? comparison_->moved_by->inverse() : Pose2();
  PolyBuilder changes;
  if (comparison_->diff) {
    MapDiff diff = *comparison_->diff;
    for (MapChange& c : diff.changes) c.pose = to_scene * c.pose;
    add_changes(changes, diff, layer_info(LayerId::kChanges).z_m);
  }
  scene_->set_layer_data(LayerId::kChanges, changes.build());
  PolyBuilder bays;
  if (comparison_->bays) {
    BayLayout layout = *comparison_->bays;
    for (Bay& b : layout.bays) b.box.pose = to_scene * b.box.pose;
    add_bays(bays, layout, layer_info(LayerId::kBays).z_m);
  }
  scene_->set_layer_data(LayerId::kBays, bays.build());
  show_reference_stats();
  emit reference_compared();
}

QString MainWindow::localised_text() const {
  if (!reference_) return QStringLiteral("-");
  if (!reference_->reference().structure())
    return tr("no structure.csv or grid.yaml beside the reference: compared in the run's frame");
  const MapTracking* t = shown_ && shown_->pipeline && shown_->pipeline->saved_tracking
                             ? &*shown_->pipeline->saved_tracking
                             : nullptr;
  if (!t) return tr("from the reference's origin: waiting for the first update step");
  QString text =
      tr("%1/%2, score %3 (%4 gated); correction %5 m, %6 deg")
          .arg(t->used)
          .arg(t->steps)
          .arg(t->last_score < 0.0 ? QStringLiteral("-") : QString::number(t->last_score, 'f', 2))
          .arg(t->gated)
          .arg(std::hypot(t->run_to_saved.x, t->run_to_saved.y), 0, 'f', 2)
          .arg(t->run_to_saved.theta * 180.0 / std::acos(-1.0), 0, 'f', 1);
  if (t->steps_since_fix >= kLostSteps)
    text += tr("; warning: no match accepted in the last %1 steps").arg(t->steps_since_fix);
  return text;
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
  stats_->set_value(tr("Localised"), localised_text());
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
