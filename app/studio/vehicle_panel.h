#pragma once
// The Vehicle dock's contents (issue 19 item 4): a map vehicle's contact-sheet tile, a caption
// (id, class, size, support, observations) and the list of scans that saw it; clicking a scan
// asks to seek there. Shows a VehicleInspection; computes nothing. GUI thread only.
#include <QWidget>

#include "app/studio/vehicle_inspector.h"

class QImage;
class QLabel;
class QListWidget;

namespace parkmap::studio {

class VehiclePanel : public QWidget {
  Q_OBJECT

 public:
  explicit VehiclePanel(QWidget* parent = nullptr);

  void show_inspection(const VehicleInspection& inspection);
  // The vehicle shown (-1: none yet), the caption, the tile and the scan list (tests).
  int vehicle_id() const { return vehicle_id_; }
  QString caption() const;
  QImage tile() const;
  QListWidget* scan_list() const { return scans_; }

 signals:
  // A scan of the list was clicked: its record index in the log.
  void seek_requested(int index);

 private:
  QLabel* image_ = nullptr;
  QLabel* caption_ = nullptr;
  QListWidget* scans_ = nullptr;
  int vehicle_id_ = -1;
};

// A BGR CV_8UC3 image as a QImage (a deep copy).
QImage qimage_of_bgr(const cv::Mat& bgr);

}  // namespace parkmap::studio
