#include "widgets/scene_view.h"

#include <vtkCoordinate.h>
#include <vtkPolyData.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

namespace parkmap {

namespace {
size_t slot(LayerId id) { return static_cast<size_t>(id); }
}  // namespace

SceneView::SceneView(QWidget* parent) : VtkView(parent) {
  // Translucent layers (faded history, particles) blended in draw order (vtkRenderStepsPass:
  // its translucent step is vtkTranslucentPass) instead of VTK 9.1's default order-independent
  // pass, which adds full-viewport float buffers, a depth copy and a composite to every render
  // (issue 8). The layers are drawn in layer_infos() order anyway, the top-down view has one
  // depth order, and the translucent layers are points that hardly overlap each other.
  renderer()->SetPass(vtkSmartPointer<vtkRenderStepsPass>::New());
  // Actors are added in draw order; with equal depth VTK keeps insertion order, and the
  // small per-layer z of layer_infos() makes the order hold in the top-down view too.
  for (const auto& info : layer_infos()) {
    auto layer = std::make_unique<SceneLayer>(info.id);
    layer->set_visible(info.on_by_default);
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
  layer(LayerId::kTrunks).set_line_width(2.0);
  layer(LayerId::kGps).set_point_size(4.0);
  layer(LayerId::kScanMatch).set_point_size(3.5);
  layer(LayerId::kScanMatch).set_line_width(2.0);
  layer(LayerId::kLoopClosures).set_line_width(3.0);
  layer(LayerId::kGrid).set_point_size(2.0);
  layer(LayerId::kTruth).set_line_width(3.0);
  layer(LayerId::kTruthPath).set_line_width(3.0);
  overlay_ = std::make_unique<SceneLayer>(LayerId::kRobot);
  overlay_->set_line_width(2.0);
  renderer()->AddActor(overlay_->actor());
}

void SceneView::clear_overlay() { set_overlay_data(nullptr); }

void SceneView::set_overlay_data(vtkSmartPointer<vtkPolyData> poly) {
  overlay_->set_data(std::move(poly));
  request_render();
}

SceneView::~SceneView() = default;

SceneLayer& SceneView::layer(LayerId id) { return *layers_[slot(id)]; }
const SceneLayer& SceneView::layer(LayerId id) const { return *layers_[slot(id)]; }

void SceneView::set_layer_data(LayerId id, vtkSmartPointer<vtkPolyData> poly) {
  layer(id).set_data(std::move(poly));
  request_render();
}

void SceneView::set_layer_labels(LayerId id, const std::vector<SceneLabel>& labels) {
  auto& pool = labels_[slot(id)];
  const QColor c = layer_color(id);
  while (pool.size() < labels.size()) {
    auto a = vtkSmartPointer<vtkTextActor>::New();
    a->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    vtkTextProperty* tp = a->GetTextProperty();
    tp->SetFontSize(12);
    tp->SetBold(true);
    tp->SetColor(c.redF(), c.greenF(), c.blueF());
    tp->SetJustificationToCentered();
    tp->SetVerticalJustificationToCentered();
    renderer()->AddActor2D(a);
    pool.push_back(a);
  }
  const bool visible = layer_drawn(id);
  for (size_t i = 0; i < pool.size(); ++i) {
    if (i < labels.size()) {
      pool[i]->SetInput(labels[i].text.c_str());
      const QColor lc = labels[i].color.isValid() ? labels[i].color : c;
      pool[i]->GetTextProperty()->SetColor(lc.redF(), lc.greenF(), lc.blueF());
      pool[i]->GetPositionCoordinate()->SetValue(labels[i].at.x(), labels[i].at.y(),
                                                 layer_info(id).z_m);
    }
    pool[i]->SetVisibility(visible && i < labels.size());
  }
  labels_used_[slot(id)] = static_cast<int>(labels.size());
  request_render();
}

int SceneView::label_count(LayerId id) const { return labels_used_[slot(id)]; }

std::string SceneView::label_text(LayerId id, int i) const {
  return labels_[slot(id)][static_cast<size_t>(i)]->GetInput();
}

void SceneView::set_layer_visible(LayerId id, bool visible) {
  if (layer(id).visible() == visible) return;
  layer(id).set_visible(visible);
  show_labels(id);
  request_render();
  emit layer_visibility_changed(id, visible);
}

void SceneView::set_layer_applicable(LayerId id, bool applicable) {
  if (layer(id).applicable() == applicable) return;
  layer(id).set_applicable(applicable);
  show_labels(id);
  request_render();
}

void SceneView::show_labels(LayerId id) {
  auto& pool = labels_[slot(id)];
  for (size_t i = 0; i < pool.size(); ++i) {
    pool[i]->SetVisibility(layer(id).drawn() && static_cast<int>(i) < labels_used_[slot(id)]);
  }
}

bool SceneView::layer_visible(LayerId id) const { return layer(id).visible(); }

void SceneView::prepare_render(bool interactive) {
  for (auto& l : layers_) l->set_coarse(interactive);
}

}  // namespace parkmap
