// MainWindow's Vehicle dock (issue 19 item 4; split from main_window.cpp to keep it short):
// picking a map vehicle and showing its inspection. The inspection itself is vehicle_inspector's.
#include <QDockWidget>
#include <QStatusBar>

#include "app/studio/main_window.h"
#include "app/studio/pipeline_worker.h"
#include "app/studio/refined_frame.h"
#include "app/studio/vehicle_inspector.h"
#include "app/studio/vehicle_panel.h"
#include "widgets/scene/slam_layers.h"
#include "widgets/scene_view.h"

namespace parkmap::studio {

bool MainWindow::inspect_vehicle_at(const Eigen::Vector2d& world) {
  if (!shown_ || !scene_->layer_drawn(LayerId::kMap)) return false;
  const Frame* f = shown_->pipeline.get();
  if (!f || !f->map) return false;
  const auto i = map_vehicle_at(*f->map, world);
  if (!i) return false;
  const MapVehicle vehicle = f->map->vehicles[static_cast<size_t>(*i)];
  statusBar()->showMessage(tr("Inspecting vehicle %1 ...").arg(vehicle.id));
  // The log belongs to the worker's thread: the inspection runs there, on the scans up to the
  // one on screen, along the trajectory the shown map was made on.
  worker_->post([this, w = worker_, frame = shown_, vehicle] {
    Trajectory trajectory = corrected_trajectory(*frame);
    if (trajectory.empty()) trajectory = frame->pipeline->mean_trajectory.to_trajectory();
    auto result = std::make_shared<const VehicleInspection>(
        inspect_vehicle(w->log(), frame->index, trajectory, vehicle));
    // Back in the UI thread; dropped if the window is gone by then.
    QMetaObject::invokeMethod(this, [this, result] { show_vehicle(*result); });
  });
  return true;
}

void MainWindow::show_vehicle(const VehicleInspection& inspection) {
  if (!vehicle_dock_) {
    vehicle_panel_ = new VehiclePanel(this);
    vehicle_dock_ = new QDockWidget(tr("Vehicle"), this);
    vehicle_dock_->setObjectName("dock_vehicle");  // saveState() key
    vehicle_dock_->setWidget(vehicle_panel_);
    addDockWidget(Qt::RightDockWidgetArea, vehicle_dock_);
    connect(vehicle_panel_, &VehiclePanel::seek_requested, this, &MainWindow::seek);
  }
  vehicle_panel_->show_inspection(inspection);
  vehicle_dock_->show();
  vehicle_dock_->raise();
  statusBar()->showMessage(
      tr("Vehicle %1: %2 scans saw it").arg(inspection.vehicle.id).arg(inspection.scans.size()),
      10000);
  emit vehicle_inspected(inspection.vehicle.id);
}

}  // namespace parkmap::studio
