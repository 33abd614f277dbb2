#include "widgets/time_plot.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <limits>

#include "widgets/palette.h"

namespace parkmap {

double TimePlot::top_of(std::vector<double> ys) {
  if (ys.empty()) return 0.0;
  const double max = *std::max_element(ys.begin(), ys.end());
  // A few outliers (the first scan's warm-up takes 100 times a typical one) would flatten the
  // rest to the floor: above twice the 99th percentile the scale stops and they are clipped.
  const auto k = static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(ys.size() - 1));
  std::nth_element(ys.begin(), ys.begin() + k, ys.end());
  const double robust = 2.0 * ys[static_cast<size_t>(k)];
  return 1.1 * (robust > 0.0 ? std::min(max, robust) : max);
}

TimePlot::TimePlot(const QString& title, QWidget* parent) : QWidget(parent), title_(title) {
  // Up to four plots share the statistics dock with its read-outs, below the layers' legend.
  setMinimumSize(200, 46);
}

int TimePlot::add_series(const QString& name, const QColor& color) {
  series_.push_back({name, color, {}});
  return static_cast<int>(series_.size()) - 1;
}

void TimePlot::add_sample(int series, double x, double y) {
  auto& s = series_.at(static_cast<size_t>(series)).samples;
  if (!s.empty() && x <= s.back().x()) {
    for (auto& other : series_) other.samples.clear();
  }
  s.emplace_back(x, y);
  while (static_cast<int>(s.size()) > capacity_) s.pop_front();
  update();
}

void TimePlot::clear() {
  for (auto& s : series_) s.samples.clear();
  update();
}

int TimePlot::sample_count(int series) const {
  return static_cast<int>(series_.at(static_cast<size_t>(series)).samples.size());
}

double TimePlot::last_value(int series) const {
  const auto& s = series_.at(static_cast<size_t>(series)).samples;
  return s.empty() ? std::numeric_limits<double>::quiet_NaN() : s.back().y();
}

void TimePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette::background());
  const QRectF area = QRectF(rect()).adjusted(44, 18, -8, -16);
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  std::vector<double> ys;
  for (const auto& s : series_) {
    for (const auto& q : s.samples) {
      x0 = std::min(x0, q.x());
      x1 = std::max(x1, q.x());
      ys.push_back(q.y());
    }
  }
  const double y1 = top_of(ys);
  p.setPen(palette::robot());
  QString legend = title_;
  for (const auto& s : series_) {
    legend += QStringLiteral("   ") + s.name +
              (s.samples.empty() ? QString()
                                 : QStringLiteral(" %1").arg(s.samples.back().y(), 0, 'g', 3));
  }
  p.drawText(QRectF(4, 2, width() - 8, 16), Qt::AlignLeft | Qt::AlignVCenter, legend);
  p.setPen(QColor(150, 150, 150));
  p.drawRect(area);
  if (!(x1 > x0)) {
    // Fewer than two samples: say so instead of an empty frame that looks like a failure.
    p.setPen(QColor(120, 120, 120));
    p.drawText(area, Qt::AlignCenter, empty_text_);
    return;
  }
  if (!(y1 > 0.0)) return;
  p.setPen(palette::robot());
  p.drawText(QRectF(0, area.top() - 6, 40, 12), Qt::AlignRight | Qt::AlignVCenter,
             QString::number(y1, 'g', 3));
  p.drawText(QRectF(0, area.bottom() - 6, 40, 12), Qt::AlignRight | Qt::AlignVCenter,
             QStringLiteral("0"));
  p.drawText(QRectF(area.left(), area.bottom() + 1, area.width(), 14), Qt::AlignRight,
             QStringLiteral("%1 s").arg(x1 - x0, 0, 'f', 1));
  p.setRenderHint(QPainter::Antialiasing);
  for (const auto& s : series_) {
    QPainterPath path;
    bool first = true;
    for (const auto& q : s.samples) {
      const QPointF pt(area.left() + (q.x() - x0) / (x1 - x0) * area.width(),
                       area.bottom() - std::min(q.y(), y1) / y1 * area.height());
      if (first) {
        path.moveTo(pt);
        first = false;
      } else {
        path.lineTo(pt);
      }
    }
    p.setPen(QPen(s.color, 1.5));
    p.drawPath(path);
  }
}

}  // namespace parkmap
