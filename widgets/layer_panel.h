#pragma once
// LayerPanel: the legend of the scene and its layer toggles in one list: a colour swatch (from
// layer_color, i.e. widgets/palette.h), the label and a check box per layer, in sync with the
// SceneView. GUI thread only.
#include <QWidget>
#include <array>

#include "widgets/scene/layer_id.h"

class QCheckBox;

namespace parkmap {

class SceneView;

// A small square swatch of `color` (for legends).
QIcon swatch_icon(const QColor& color, int px = 14);

class LayerPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LayerPanel(SceneView* scene, QWidget* parent = nullptr);
  QCheckBox* check_box(LayerId id) const { return boxes_[static_cast<size_t>(id)]; }
  // A layer that does not apply to the open log (`why` not empty) is left out of the list (and
  // the scene does not draw it: SceneView::set_layer_applicable); empty `why` lists it again.
  void set_applicable(LayerId id, const QString& why);

 private:
  std::array<QCheckBox*, kLayerCount> boxes_{};
};

}  // namespace parkmap
