#include "app/studio/vehicle_panel.h"

#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QPixmap>
#include <QVBoxLayout>

#include "widgets/scene/slam_layers.h"

namespace parkmap::studio {

QImage qimage_of_bgr(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return {};
  return QImage(bgr.data, bgr.cols, bgr.rows, static_cast<qsizetype>(bgr.step),
                QImage::Format_BGR888)
      .copy();
}

VehiclePanel::VehiclePanel(QWidget* parent) : QWidget(parent) {
  auto* column = new QVBoxLayout(this);
  image_ = new QLabel(this);
  image_->setAlignment(Qt::AlignCenter);
  caption_ = new QLabel(tr("Click a map vehicle in the scene"), this);
  caption_->setWordWrap(true);
  scans_ = new QListWidget(this);
  scans_->setToolTip(tr("The scans with points on the vehicle's box: click one to seek there"));
  column->addWidget(image_);
  column->addWidget(caption_);
  column->addWidget(scans_, 1);
  connect(scans_, &QListWidget::itemClicked, this,
          [this](QListWidgetItem* item) { emit seek_requested(item->data(Qt::UserRole).toInt()); });
}

void VehiclePanel::show_inspection(const VehicleInspection& inspection) {
  vehicle_id_ = inspection.vehicle.id;
  image_->setPixmap(QPixmap::fromImage(qimage_of_bgr(inspection.tile)));
  caption_->setText(tr("%1\n%2 of %3 scans saw it (points on its box)")
                        .arg(QString::fromStdString(describe_map_vehicle(inspection.vehicle)))
                        .arg(inspection.scans.size())
                        .arg(inspection.scans_placed));
  scans_->clear();
  for (const VehicleScan& s : inspection.scans) {
    auto* item = new QListWidgetItem(tr("scan %1  t %2 s  %3 points")
                                         .arg(s.index)
                                         .arg(s.t_s - inspection.t0_s, 0, 'f', 2)
                                         .arg(s.points),
                                     scans_);
    item->setData(Qt::UserRole, s.index);
  }
}

QString VehiclePanel::caption() const { return caption_->text(); }

QImage VehiclePanel::tile() const { return image_->pixmap().toImage(); }

}  // namespace parkmap::studio
