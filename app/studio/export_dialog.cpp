#include "app/studio/export_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <cmath>

namespace parkmap::studio {

namespace {

// "LAT,LON,HEADING_DEG" (as `parkmap export --origin`); nullopt with `error` when malformed.
std::optional<GeoOrigin> parse_origin(const QString& text, QString* error) {
  const QStringList parts = text.split(',', Qt::SkipEmptyParts);
  bool ok[3] = {false, false, false};
  if (parts.size() == 3) {
    const GeoOrigin o{parts[0].trimmed().toDouble(&ok[0]), parts[1].trimmed().toDouble(&ok[1]),
                      parts[2].trimmed().toDouble(&ok[2])};
    if (ok[0] && ok[1] && ok[2] && std::abs(o.lat_deg) <= 90.0 && std::abs(o.lon_deg) <= 180.0 &&
        std::isfinite(o.heading_deg)) {
      return o;
    }
  }
  if (error) {
    *error = QStringLiteral(
                 "origin: expected LAT,LON,HEADING_DEG with |lat| <= 90 and |lon| <= "
                 "180 (e.g. 45.1885,5.7245,90), got '%1'")
                 .arg(text);
  }
  return std::nullopt;
}

}  // namespace

ExportDialog::ExportDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Export map"));
  auto* form = new QFormLayout(this);
  dir_ = new QLineEdit;
  dir_->setObjectName("dir");
  dir_->setMinimumWidth(320);
  auto* browse = new QPushButton(tr("Browse..."));
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Export into"), dir_->text());
    if (!d.isEmpty()) dir_->setText(d);
  });
  auto* dir_row = new QHBoxLayout;
  dir_row->addWidget(dir_, 1);
  dir_row->addWidget(browse);
  form->addRow(tr("Folder"), dir_row);
  for (const auto& [format, name] : state_export_formats()) {
    auto* box = new QCheckBox(name);
    box->setChecked(true);
    formats_.emplace_back(format, box);
    form->addRow(format == "json" ? tr("Files") : QString(), box);
  }
  scan_points_ = new QCheckBox(tr("draw the scan points (SVG, PNG)"));
  form->addRow(QString(), scan_points_);
  png_px_per_m_ = new QDoubleSpinBox;
  png_px_per_m_->setRange(1.0, 200.0);
  png_px_per_m_->setSuffix(tr(" px/m"));
  png_px_per_m_->setValue(ExportOptions{}.png_px_per_m);
  form->addRow(tr("PNG resolution"), png_px_per_m_);
  origin_ = new QLineEdit;
  origin_->setObjectName("origin");
  origin_->setPlaceholderText(tr("LAT,LON,HEADING_DEG (empty: local metres)"));
  form->addRow(tr("GeoJSON origin"), origin_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    if (const QString e = origin_error(); !e.isEmpty()) {
      QMessageBox::warning(this, windowTitle(), e);
    } else if (dir_->text().trimmed().isEmpty()) {
      QMessageBox::warning(this, windowTitle(), tr("Choose a folder to export into."));
    } else {
      accept();
    }
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

StateExportRequest ExportDialog::request() const {
  StateExportRequest r;
  r.dir = dir_->text().trimmed();
  r.formats.clear();
  for (const auto& [format, box] : formats_) {
    if (box->isChecked()) r.formats << format;
  }
  r.scan_points = scan_points_->isChecked();
  r.options.png_px_per_m = png_px_per_m_->value();
  if (!origin_->text().trimmed().isEmpty())
    r.options.origin = parse_origin(origin_->text(), nullptr);
  return r;
}

void ExportDialog::set_request(const StateExportRequest& r) {
  dir_->setText(r.dir);
  for (const auto& [format, box] : formats_) box->setChecked(r.formats.contains(format));
  scan_points_->setChecked(r.scan_points);
  png_px_per_m_->setValue(r.options.png_px_per_m);
  origin_->setText(r.options.origin ? QStringLiteral("%1,%2,%3")
                                          .arg(r.options.origin->lat_deg, 0, 'g', 12)
                                          .arg(r.options.origin->lon_deg, 0, 'g', 12)
                                          .arg(r.options.origin->heading_deg, 0, 'g', 12)
                                    : QString());
}

QString ExportDialog::origin_error() const {
  const QString text = origin_->text().trimmed();
  QString error;
  if (!text.isEmpty()) parse_origin(text, &error);
  return error;
}

}  // namespace parkmap::studio
