#pragma once
// SceneLayer: one toggleable layer of the scene view, an actor drawing a polydata built by
// PolyBuilder (points as round sprites, lines with a width, colours from the "colors" array).
// A point layer larger than its point budget also keeps a decimated copy (point_lod.h), drawn
// instead of the full data while the camera moves (set_coarse). GUI thread only.
#include <vtkSmartPointer.h>

#include "widgets/scene/layer_id.h"
#include "widgets/scene/point_lod.h"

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

  // Level of detail: the decimated copy of the data (null when the data is within budget) and
  // whether it is drawn instead of the data.
  void set_lod_options(const PointLodOptions& options);
  const PointLod& lod() const { return lod_; }
  void set_coarse(bool coarse);
  bool coarse() const { return coarse_; }

  // Visibility is the user's choice (visible) and whether the layer applies to the open log
  // (applicable, e.g. no GPS layer without GPS fixes); the actor is drawn when both hold.
  void set_visible(bool visible);
  bool visible() const { return visible_; }
  void set_applicable(bool applicable);
  bool applicable() const { return applicable_; }
  bool drawn() const { return visible_ && applicable_; }
  void set_point_size(double px);
  void set_line_width(double px);

 private:
  LayerId id_;
  vtkSmartPointer<vtkPolyData> data_;
  vtkSmartPointer<vtkPolyDataMapper> mapper_;
  vtkSmartPointer<vtkActor> actor_;
  PointLodOptions lod_options_;
  PointLod lod_;
  // A mapper of its own keeps the decimated copy's GPU buffers across switches.
  vtkSmartPointer<vtkPolyDataMapper> lod_mapper_;
  bool coarse_ = false;
  bool visible_ = true;
  bool applicable_ = true;
};

}  // namespace parkmap
