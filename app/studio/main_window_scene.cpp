// MainWindow's pointer in the scene (split from main_window.cpp to keep it short): the hover
// readout and tooltips, the measuring tool, fitting the view.
#include <QLabel>
#include <QToolTip>

#include "app/studio/main_window.h"
#include "widgets/scene/detection_layers.h"
#include "widgets/scene/slam_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {

void MainWindow::on_cursor(double x, double y) {
  cursor_label_->setText(tr("x %1 m  y %2 m").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2));
  // Hover: the rejection reason and support of the hypothesis under the cursor, else the map
  // vehicle under it.
  if (!shown_) return;
  std::string tip;
  const bool boxes_visible = scene_->layer_visible(LayerId::kAccepted) ||
                             scene_->layer_visible(LayerId::kRejected) ||
                             scene_->layer_visible(LayerId::kHypotheses);
  if (boxes_visible && shown_->detection) {
    if (const auto i = hypothesis_at(*shown_->detection, shown_->sensor_world, {x, y})) {
      tip = describe_hypothesis(shown_->detection->hypotheses[static_cast<size_t>(*i)]);
    }
  }
  const Frame* f = shown_->pipeline.get();
  if (tip.empty() && f && f->map && scene_->layer_visible(LayerId::kMap)) {
    if (const auto i = map_vehicle_at(*f->map, {x, y})) {
      tip = describe_map_vehicle(f->map->vehicles[static_cast<size_t>(*i)]);
    }
  }
  if (tip.empty()) {
    QToolTip::hideText();
  } else {
    QToolTip::showText(QCursor::pos(), QString::fromStdString(tip), scene_);
  }
}

void MainWindow::set_measuring(bool on) {
  measuring_ = on;
  measure_.clear();
  scene_->clear_overlay();
  measure_label_->setText(on ? measure_.describe() : QString());
  scene_->setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

void MainWindow::measure_click(const Eigen::Vector2d& world) {
  measure_.click(world);
  PolyBuilder b;
  measure_.build(b, 0.2);
  scene_->set_overlay_data(b.build());
  measure_label_->setText(measure_.describe());
}

void MainWindow::fit_to_frame() {
  if (!shown_) return;
  Eigen::Vector2d lo, hi;
  scan_bounds(*shown_, lo, hi);
  scene_->fit_world_rect(lo, hi, 0.05);
}

void MainWindow::fit_to_map() {
  Eigen::Vector2d lo, hi;
  if (frame_scene_.extent(lo, hi)) scene_->fit_world_rect(lo, hi, 0.03);
}

}  // namespace parkmap::studio
