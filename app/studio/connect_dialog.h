#pragma once
// "Connect to scanner" dialog: the serial ports QSerialPortInfo finds (editable, so a pty
// path such as /dev/pts/3 can be typed), the session baud rate, the LMS variant, the units and
// an optional loopback UDP port for odometry. GUI thread only.
#include <QDialog>

#include "app/studio/serial_settings.h"

class QComboBox;
class QSpinBox;

namespace parkmap::studio {

class ConnectDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ConnectDialog(QWidget* parent = nullptr);

  SerialSettings settings() const;
  void set_settings(const SerialSettings& s);
  // Re-reads the list of serial ports (keeps the current text).
  void refresh_ports();

  QComboBox* port_box() const { return port_; }

 private:
  QComboBox* port_ = nullptr;
  QComboBox* baud_ = nullptr;
  QComboBox* variant_ = nullptr;
  QComboBox* units_ = nullptr;
  QSpinBox* odometry_port_ = nullptr;
};

}  // namespace parkmap::studio
