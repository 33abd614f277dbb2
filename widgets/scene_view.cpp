#include "widgets/scene_view.h"

#include <vtkRenderer.h>

namespace parkmap {

namespace {
size_t slot(LayerId id) { return static_cast<size_t>(id); }
}  // namespace

SceneView::SceneView(QWidget* parent) : VtkView(parent) {
  // Actors are added in draw order; with equal depth VTK keeps insertion order, and the
  // small per-layer z of layer_infos() makes the order hold in the top-down view too.
  for (const auto& info : layer_infos()) {
    auto layer = std::make_unique<SceneLayer>(info.id);
    renderer()->AddActor(layer->actor());
    layers_[slot(info.id)] = std::move(layer);
  }
  layer(LayerId::kHistory).set_point_size(2.0);
  layer(LayerId::kScan).set_point_size(4.5);
  layer(LayerId::kSegments).set_line_width(3.0);
  layer(LayerId::kAccepted).set_line_width(2.5);
  layer(LayerId::kRejected).set_line_width(1.5);
  layer(LayerId::kMap).set_line_width(2.5);
  layer(LayerId::kParticles).set_line_width(1.0);
  layer(LayerId::kMeanTrajectory).set_line_width(2.0);
  layer(LayerId::kBestTrajectory).set_line_width(2.0);
  layer(LayerId::kRobot).set_line_width(3.0);
}

SceneView::~SceneView() = default;

SceneLayer& SceneView::layer(LayerId id) { return *layers_[slot(id)]; }
const SceneLayer& SceneView::layer(LayerId id) const { return *layers_[slot(id)]; }

void SceneView::set_layer_data(LayerId id, vtkSmartPointer<vtkPolyData> poly) {
  layer(id).set_data(std::move(poly));
  request_render();
}

void SceneView::set_layer_visible(LayerId id, bool visible) {
  if (layer(id).visible() == visible) return;
  layer(id).set_visible(visible);
  request_render();
  emit layer_visibility_changed(id, visible);
}

bool SceneView::layer_visible(LayerId id) const { return layer(id).visible(); }

}  // namespace parkmap
