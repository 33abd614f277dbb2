#include "widgets/scene/scene_layer.h"

#include <vtkActor.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

namespace parkmap {

namespace {
void configure(vtkPolyDataMapper& m) {
  // Colours are RGBA bytes per point ("colors"), used as they are.
  m.SetScalarModeToUsePointData();
  m.SetColorModeToDirectScalars();
  m.ScalarVisibilityOn();
}

// Whether any point colour of `poly` ("colors", RGBA bytes) is translucent.
bool has_translucent_colors(vtkPolyData& poly) {
  auto* c = vtkUnsignedCharArray::SafeDownCast(poly.GetPointData()->GetScalars());
  if (c == nullptr || c->GetNumberOfComponents() != 4) return false;
  const unsigned char* rgba = c->GetPointer(0);
  const vtkIdType n = c->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i) {
    if (rgba[4 * i + 3] < 255) return true;
  }
  return false;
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
  // Told instead of asked: otherwise VTK asks every render, several times per actor, whether
  // the colours are opaque (vtkScalarsToColors::IsOpaque: the range of the alpha component of
  // each new array through vtkSMPTools, with a thread-pool dispatch and a sysfs read of the CPU
  // count per call; issue 8's profile). The decimated copy keeps colours of the data.
  const bool translucent = has_translucent_colors(*data_);
  actor_->SetForceOpaque(!translucent);
  actor_->SetForceTranslucent(translucent);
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

void SceneLayer::set_visible(bool visible) {
  visible_ = visible;
  actor_->SetVisibility(drawn());
}
void SceneLayer::set_applicable(bool applicable) {
  applicable_ = applicable;
  actor_->SetVisibility(drawn());
}
void SceneLayer::set_point_size(double px) {
  actor_->GetProperty()->SetPointSize(static_cast<float>(px));
}
void SceneLayer::set_line_width(double px) {
  actor_->GetProperty()->SetLineWidth(static_cast<float>(px));
}

}  // namespace parkmap
