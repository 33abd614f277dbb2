#include "widgets/marked_slider.h"

#include <QPainter>
#include <QStyle>
#include <QStyleOptionSlider>

#include "widgets/palette.h"

namespace parkmap {

MarkedSlider::MarkedSlider(QWidget* parent) : QSlider(Qt::Horizontal, parent) {}

void MarkedSlider::set_marks(std::vector<int> values) {
  if (values == marks_) return;
  marks_ = std::move(values);
  update();
}

int MarkedSlider::mark_x(int value) const {
  QStyleOptionSlider opt;
  initStyleOption(&opt);
  const QRect groove =
      style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderGroove, this);
  const QRect handle =
      style()->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, this);
  // The handle's centre travels over the groove less one handle width (QStyle's own mapping).
  const int span = std::max(1, groove.width() - handle.width());
  return groove.left() + handle.width() / 2 +
         QStyle::sliderPositionFromValue(minimum(), maximum(), value, span, opt.upsideDown);
}

void MarkedSlider::paintEvent(QPaintEvent* event) {
  QSlider::paintEvent(event);
  if (marks_.empty()) return;
  QPainter p(this);
  p.setPen(QPen(palette::rejected_match(), 2.0));
  // Ticks of a quarter of the height at the top and the bottom edge: clear of the handle.
  const int tick = std::max(3, height() / 4);
  for (const int v : marks_) {
    if (v < minimum() || v > maximum()) continue;
    const int x = mark_x(v);
    p.drawLine(x, 0, x, tick - 1);
    p.drawLine(x, height() - tick, x, height() - 1);
  }
}

}  // namespace parkmap
