#pragma once
// Status-bar widget of a live scanner session: a coloured dot (green streaming, amber
// connecting or reconnecting, red failed, grey off), frames/s, CRC errors, reconnects, and a
// Record button. GUI thread only.
#include <QWidget>

#include "app/studio/serial_live_source.h"

class QLabel;
class QToolButton;

namespace parkmap::studio {

class LiveIndicator : public QWidget {
  Q_OBJECT

 public:
  explicit LiveIndicator(QWidget* parent = nullptr);

  void set_stats(const LiveStats& stats);
  void set_message(const QString& message);
  // The text shown (for tests and tooltips), e.g. "streaming  37 fr/s  CRC 0  reconnects 1".
  QString text() const;
  QToolButton* record_button() const { return record_; }
  // The dot's colour for a state.
  static QColor state_color(lms::LmsState state);

 signals:
  void record_toggled(bool on);

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  QLabel* label_ = nullptr;
  QToolButton* record_ = nullptr;
  LiveStats stats_;
};

}  // namespace parkmap::studio
