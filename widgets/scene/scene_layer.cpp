#include "widgets/scene/scene_layer.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

namespace parkmap {

namespace {
void configure(vtkPolyDataMapper& m) {
  // Colours are RGBA bytes per point ("colors"), used as they are.
  m.SetScalarModeToUsePointData();
  m.SetColorModeToDirectScalars();
  m.ScalarVisibilityOn();
}
}  // namespace

SceneLayer::SceneLayer(LayerId id)
    : id_(id),
      data_(vtkSmartPointer<vtkPolyData>::New()),
      mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      actor_(vtkSmartPointer<vtkActor>::New()),
      lod_mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()) {
  mapper_->SetInputData(data_);
  configure(*mapper_);
  configure(*lod_mapper_);
  actor_->SetMapper(mapper_);
  vtkProperty* prop = actor_->GetProperty();
  prop->SetLighting(false);  // flat 2D colours, identical to the legend
  prop->SetPointSize(4.0);
  prop->SetLineWidth(1.5);
  prop->SetRenderPointsAsSpheres(true);
}

SceneLayer::~SceneLayer() = default;

vtkActor* SceneLayer::actor() const { return actor_; }
vtkPolyData* SceneLayer::data() const { return data_; }

void SceneLayer::set_data(vtkSmartPointer<vtkPolyData> poly) {
  data_ = poly ? poly : vtkSmartPointer<vtkPolyData>::New();
  mapper_->SetInputData(data_);
  lod_ = decimate_points(*data_, lod_options_.budget_points);
  lod_mapper_->SetInputData(lod_.poly ? lod_.poly.Get() : data_.Get());
  set_coarse(coarse_);
}

void SceneLayer::set_lod_options(const PointLodOptions& options) {
  lod_options_ = options;
  set_data(data_);
}

void SceneLayer::set_coarse(bool coarse) {
  coarse_ = coarse;
  vtkPolyDataMapper* want = coarse_ && lod_.poly ? lod_mapper_.Get() : mapper_.Get();
  if (actor_->GetMapper() != want) actor_->SetMapper(want);
}

void SceneLayer::set_visible(bool visible) { actor_->SetVisibility(visible); }
bool SceneLayer::visible() const { return actor_->GetVisibility() != 0; }
void SceneLayer::set_point_size(double px) {
  actor_->GetProperty()->SetPointSize(static_cast<float>(px));
}
void SceneLayer::set_line_width(double px) {
  actor_->GetProperty()->SetLineWidth(static_cast<float>(px));
}

}  // namespace parkmap
