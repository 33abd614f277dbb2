#include "app/studio/live_indicator.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QToolButton>

namespace parkmap::studio {

namespace {
constexpr int kDot = 12;
}

LiveIndicator::LiveIndicator(QWidget* parent) : QWidget(parent) {
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(kDot + 10, 0, 0, 0);
  label_ = new QLabel;
  label_->setMinimumWidth(260);
  record_ = new QToolButton;
  record_->setText("Record");
  record_->setCheckable(true);
  record_->setToolTip("Record the live session to a native log (replays byte for byte)");
  connect(record_, &QToolButton::toggled, this, &LiveIndicator::record_toggled);
  row->addWidget(label_);
  row->addWidget(record_);
  set_stats(LiveStats{});
}

QColor LiveIndicator::state_color(lms::LmsState state) {
  switch (state) {
    case lms::LmsState::kStreaming:
      return QColor(40, 170, 60);
    case lms::LmsState::kFailed:
      return QColor(210, 40, 40);
    case lms::LmsState::kIdle:
    case lms::LmsState::kStopped:
      return QColor(140, 140, 140);
    default:
      return QColor(235, 160, 20);
  }
}

void LiveIndicator::set_stats(const LiveStats& s) {
  stats_ = s;
  QString text = QString("%1  %2 fr/s  CRC %3  reconnects %4")
                     .arg(lms::state_name(s.state))
                     .arg(s.frames_per_s, 0, 'f', 0)
                     .arg(s.crc_errors)
                     .arg(s.reconnects);
  if (s.recording) text += QString("  REC %1").arg(s.recorded_telegrams);
  label_->setText(text);
  {
    const QSignalBlocker block(record_);
    record_->setChecked(s.recording);
  }
  update();
}

void LiveIndicator::set_message(const QString& message) { setToolTip(message); }

QString LiveIndicator::text() const { return label_->text(); }

void LiveIndicator::paintEvent(QPaintEvent* event) {
  QWidget::paintEvent(event);
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.setPen(Qt::NoPen);
  p.setBrush(state_color(stats_.state));
  p.drawEllipse(QRect(4, (height() - kDot) / 2, kDot, kDot));
}

}  // namespace parkmap::studio
