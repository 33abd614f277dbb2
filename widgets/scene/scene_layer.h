#pragma once
// SceneLayer: one toggleable layer of the scene view, an actor drawing a polydata built by
// PolyBuilder (points as round sprites, lines with a width, colours from the "colors" array).
// GUI thread only.
#include <vtkSmartPointer.h>

#include "widgets/scene/layer_id.h"

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;

namespace parkmap {

class SceneLayer {
 public:
  explicit SceneLayer(LayerId id);
  ~SceneLayer();
  SceneLayer(const SceneLayer&) = delete;
  SceneLayer& operator=(const SceneLayer&) = delete;

  LayerId id() const { return id_; }
  vtkActor* actor() const;
  // The data drawn (never null; empty until set).
  vtkPolyData* data() const;
  void set_data(vtkSmartPointer<vtkPolyData> poly);

  void set_visible(bool visible);
  bool visible() const;
  void set_point_size(double px);
  void set_line_width(double px);

 private:
  LayerId id_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
};

}  // namespace parkmap
