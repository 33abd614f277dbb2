#pragma once
// File > Export dialog: the output folder, which formats (map.json, vehicles.csv, map.svg,
// map.png, map.geojson), whether to draw the scan points, the PNG resolution and an optional
// WGS84 origin for the GeoJSON. The result is a StateExportRequest. GUI thread only.
#include <QDialog>

#include "app/studio/state_export.h"

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;

namespace parkmap::studio {

class ExportDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ExportDialog(QWidget* parent = nullptr);

  // The request the dialog shows; the origin is left unset when its field is empty or invalid
  // (origin_error() says why).
  StateExportRequest request() const;
  void set_request(const StateExportRequest& request);
  // Empty when the origin field is empty or reads as LAT,LON,HEADING_DEG within range.
  QString origin_error() const;

 private:
  QLineEdit* dir_ = nullptr;
  std::vector<std::pair<QString, QCheckBox*>> formats_;
  QCheckBox* scan_points_ = nullptr;
  QDoubleSpinBox* png_px_per_m_ = nullptr;
  QLineEdit* origin_ = nullptr;
};

}  // namespace parkmap::studio
