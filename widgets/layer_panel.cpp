#include "widgets/layer_panel.h"

#include <QCheckBox>
#include <QIcon>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QVBoxLayout>

#include "widgets/palette.h"
#include "widgets/scene_view.h"

namespace parkmap {

QIcon swatch_icon(const QColor& color, int px) {
  QPixmap pm(px, px);
  pm.fill(Qt::transparent);
  QPainter p(&pm);
  p.fillRect(QRect(1, 1, px - 2, px - 2), color);
  p.setPen(QColor(90, 90, 90));
  p.drawRect(QRect(1, 1, px - 3, px - 3));
  return QIcon(pm);
}

LayerPanel::LayerPanel(SceneView* scene, QWidget* parent) : QWidget(parent) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(4, 4, 4, 4);
  // Listed top layer first, as a legend reads.
  const auto& infos = layer_infos();
  for (auto it = infos.rbegin(); it != infos.rend(); ++it) {
    const LayerId id = it->id;
    auto* box = new QCheckBox(
        QString::fromUtf8(it->label.data(), static_cast<int>(it->label.size())), this);
    box->setObjectName(QString::fromUtf8(it->name.data(), static_cast<int>(it->name.size())));
    box->setIcon(swatch_icon(layer_color(id)));
    box->setChecked(scene->layer_visible(id));
    box->setToolTip(tr("--layers name: %1").arg(box->objectName()));
    column->addWidget(box);
    boxes_[static_cast<size_t>(id)] = box;
    connect(box, &QCheckBox::toggled, scene,
            [scene, id](bool on) { scene->set_layer_visible(id, on); });
  }
  connect(scene, &SceneView::layer_visibility_changed, this,
          [this](LayerId id, bool on) { boxes_[static_cast<size_t>(id)]->setChecked(on); });
  // The heat-map ramp of the histogram view, for completeness of the legend.
  auto* heat = new QLabel(this);
  QPixmap ramp(120, 10);
  QPainter p(&ramp);
  for (int x = 0; x < ramp.width(); ++x) {
    p.setPen(palette::heat(x / static_cast<double>(ramp.width() - 1)));
    p.drawLine(x, 0, x, ramp.height());
  }
  p.end();
  heat->setPixmap(ramp);
  heat->setToolTip(tr("pose histogram: low to high"));
  column->addWidget(new QLabel(tr("Histogram (low to high):"), this));
  column->addWidget(heat);
  column->addStretch(1);
}

void LayerPanel::set_applicable(LayerId id, const QString& why) {
  QCheckBox* box = boxes_[static_cast<size_t>(id)];
  box->setVisible(why.isEmpty());
  box->setToolTip(why.isEmpty() ? tr("--layers name: %1").arg(box->objectName()) : why);
}

}  // namespace parkmap
