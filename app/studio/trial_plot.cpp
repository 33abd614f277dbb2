#include "app/studio/trial_plot.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>

#include "widgets/palette.h"

namespace parkmap::studio {

TrialPlot::TrialPlot(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 120); }

void TrialPlot::reset(int budget) {
  budget_ = std::max(1, budget);
  values_.clear();
  best_.clear();
  update();
}

void TrialPlot::add_trial(double objective) {
  values_.push_back(objective);
  best_.push_back(best_.empty() ? objective : std::max(best_.back(), objective));
  update();
}

void TrialPlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette::background());
  const QRectF area = QRectF(rect()).adjusted(44, 18, -10, -16);
  p.setPen(palette::robot());
  QString legend = tr("objective by trial");
  if (!values_.empty()) {
    legend +=
        tr("   last %1   best %2").arg(values_.back(), 0, 'f', 3).arg(best_.back(), 0, 'f', 3);
  }
  p.drawText(QRectF(4, 2, width() - 8, 16), Qt::AlignLeft | Qt::AlignVCenter, legend);
  p.setPen(QColor(150, 150, 150));
  p.drawRect(area);
  if (values_.empty()) {
    p.setPen(QColor(120, 120, 120));
    p.drawText(area, Qt::AlignCenter, tr("no trials yet"));
    return;
  }
  // The objective is at most 1 (an F1); below the floor it can go negative: show all of it.
  const auto [lo_it, hi_it] = std::minmax_element(values_.begin(), values_.end());
  const double y0 = std::min(0.0, *lo_it), y1 = std::max(*hi_it, y0 + 1e-6) + 0.02;
  const auto at = [&](size_t i, double y) {
    const double fx = budget_ > 1 ? static_cast<double>(i) / (budget_ - 1) : 0.5;
    return QPointF(area.left() + std::min(fx, 1.0) * area.width(),
                   area.bottom() - (y - y0) / (y1 - y0) * area.height());
  };
  p.setPen(palette::robot());
  p.drawText(QRectF(0, area.top() - 6, 40, 12), Qt::AlignRight | Qt::AlignVCenter,
             QString::number(y1, 'f', 2));
  p.drawText(QRectF(0, area.bottom() - 6, 40, 12), Qt::AlignRight | Qt::AlignVCenter,
             QString::number(y0, 'f', 2));
  p.drawText(QRectF(area.left(), area.bottom() + 1, area.width(), 14), Qt::AlignRight,
             tr("trial %1 of %2").arg(values_.size()).arg(budget_));
  p.setRenderHint(QPainter::Antialiasing);
  QPainterPath best;
  for (size_t i = 0; i < best_.size(); ++i) {
    if (i == 0) {
      best.moveTo(at(i, best_[i]));
    } else {
      best.lineTo(at(i, best_[i]));
    }
  }
  p.setPen(QPen(palette::accepted_box(), 2.0));
  p.drawPath(best);
  p.setPen(Qt::NoPen);
  p.setBrush(palette::hypothesis_stage1());
  for (size_t i = 0; i < values_.size(); ++i) p.drawEllipse(at(i, values_[i]), 2.5, 2.5);
}

}  // namespace parkmap::studio
