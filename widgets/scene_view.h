#pragma once
// SceneView: the top-down scene (VtkView) with one SceneLayer per LayerId, in the draw order of
// layer_infos(). Callers hand it polydata per layer (built with PolyBuilder by the scene
// builders); it owns visibility and draw styles. GUI thread only.
#include <array>
#include <memory>

#include "widgets/scene/layer_id.h"
#include "widgets/scene/scene_layer.h"
#include "widgets/scene/slam_layers.h"
#include "widgets/vtk_view.h"

class vtkTextActor;

namespace parkmap {

class SceneView : public VtkView {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  SceneLayer& layer(LayerId id);
  const SceneLayer& layer(LayerId id) const;
  void set_layer_data(LayerId id, vtkSmartPointer<vtkPolyData> poly);

  // The user's choice of a layer (menus, legend, --layers); kept while a layer does not apply.
  void set_layer_visible(LayerId id, bool visible);
  bool layer_visible(LayerId id) const;
  // Whether a layer applies to the open log (false: not drawn, whatever its visibility).
  void set_layer_applicable(LayerId id, bool applicable);
  bool layer_applicable(LayerId id) const { return layer(id).applicable(); }
  // Visible and applicable: what the view draws.
  bool layer_drawn(LayerId id) const { return layer(id).drawn(); }

  // Text labels of a layer (map vehicle ids), shown with the layer.
  void set_layer_labels(LayerId id, const std::vector<SceneLabel>& labels);
  int label_count(LayerId id) const;
  // The text of a layer's label i in [0, label_count) (tests).
  std::string label_text(LayerId id, int i) const;

  // Tool graphics (the measure tool) drawn over every layer, not toggleable.
  void set_overlay_data(vtkSmartPointer<vtkPolyData> poly);
  void clear_overlay();

 signals:
  void layer_visibility_changed(LayerId id, bool visible);

 protected:
  // While the camera moves, large point layers draw their level of detail (point_lod.h).
  void prepare_render(bool interactive) override;

 private:
  void show_labels(LayerId id);  // a layer's labels follow whether it is drawn

  std::array<std::unique_ptr<SceneLayer>, kLayerCount> layers_;  // indexed by LayerId
  std::unique_ptr<SceneLayer> overlay_;
  // Label actors per layer, reused between frames (grown as needed, extra ones hidden).
  std::array<std::vector<vtkSmartPointer<vtkTextActor>>, kLayerCount> labels_;
  std::array<int, kLayerCount> labels_used_{};
};

}  // namespace parkmap
