#include "app/studio/connect_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSpinBox>

namespace parkmap::studio {

ConnectDialog::ConnectDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle("Connect to SICK LMS 2xx");
  auto* form = new QFormLayout;
  port_ = new QComboBox;
  port_->setEditable(true);
  port_->setMinimumContentsLength(24);
  auto* refresh = new QPushButton("Refresh");
  connect(refresh, &QPushButton::clicked, this, &ConnectDialog::refresh_ports);
  auto* port_row = new QHBoxLayout;
  port_row->addWidget(port_, 1);
  port_row->addWidget(refresh);
  form->addRow("Port", port_row);

  baud_ = new QComboBox;
  for (const int b : {9600, 19200, 38400, 500000}) baud_->addItem(QString::number(b), b);
  baud_->setCurrentIndex(2);
  baud_->setToolTip(
      "Session rate after the handshake (the scanner starts at 9600). 500000 "
      "needs an RS-422 adapter.");
  form->addRow("Baud", baud_);

  variant_ = new QComboBox;
  for (const char* v : {"180x1", "180x0.5", "100x1", "100x0.5", "100x0.25"}) {
    variant_->addItem(QString("%1 deg").arg(QString(v).replace("x", " deg / ")), QString(v));
  }
  variant_->setCurrentIndex(1);
  form->addRow("Variant", variant_);

  units_ = new QComboBox;
  units_->addItem("cm (80 m range)", false);
  units_->addItem("mm (8 m range)", true);
  form->addRow("Units", units_);

  odometry_port_ = new QSpinBox;
  odometry_port_->setRange(0, 65535);
  odometry_port_->setSpecialValueText("none (laser-only)");
  odometry_port_->setToolTip("Loopback UDP port receiving 'ODOM t x y theta' lines");
  form->addRow("Odometry UDP", odometry_port_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText("Connect");
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
  setLayout(form);
  refresh_ports();
}

void ConnectDialog::refresh_ports() {
  const QString current = port_->currentText();
  port_->clear();
  for (const auto& info : QSerialPortInfo::availablePorts()) {
    QString label = info.systemLocation();
    if (!info.description().isEmpty()) label += "  (" + info.description() + ")";
    port_->addItem(label, info.systemLocation());
  }
  if (!current.isEmpty()) port_->setEditText(current);
}

SerialSettings ConnectDialog::settings() const {
  SerialSettings s;
  const int i = port_->findText(port_->currentText());
  s.port = i >= 0 && port_->itemData(i).isValid() ? port_->itemData(i).toString()
                                                  : port_->currentText().trimmed();
  s.baud = baud_->currentData().toInt();
  s.variant = lms::LmsVariant::parse(variant_->currentData().toString().toStdString())
                  .value_or(lms::LmsVariant{});
  s.units_mm = units_->currentData().toBool();
  s.odometry_udp_port = odometry_port_->value();
  return s;
}

void ConnectDialog::set_settings(const SerialSettings& s) {
  port_->setEditText(s.port);
  baud_->setCurrentIndex(std::max(0, baud_->findData(s.baud)));
  variant_->setCurrentIndex(
      std::max(0, variant_->findData(QString::fromStdString(s.variant.to_string()))));
  units_->setCurrentIndex(s.units_mm ? 1 : 0);
  odometry_port_->setValue(s.odometry_udp_port);
}

}  // namespace parkmap::studio
