#include "widgets/histogram_view.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "core/geometry/angle.h"
#include "widgets/heat_map.h"
#include "widgets/palette.h"

namespace parkmap {

// Paints the heat image scaled to fit (aspect kept) and the peaks over it.
class HistogramCanvas : public QWidget {
 public:
  explicit HistogramCanvas(QWidget* parent) : QWidget(parent) { setMinimumSize(160, 160); }

  void set(QImage image, QRect cells, HistogramGrid grid, std::vector<PeakMarker> peaks) {
    image_ = std::move(image);
    cells_ = cells;
    grid_ = grid;
    peaks_ = std::move(peaks);
    update();
  }
  const QImage& image() const { return image_; }

  QRectF target() const {
    if (image_.isNull()) return {};
    const double s = std::min(width() / static_cast<double>(image_.width()),
                              height() / static_cast<double>(image_.height()));
    const QSizeF size(image_.width() * s, image_.height() * s);
    return QRectF(QPointF((width() - size.width()) / 2, (height() - size.height()) / 2), size);
  }

  std::optional<QPointF> pos_of(const Eigen::Vector2d& xy) const {
    if (image_.isNull() || grid_.xy_resolution_m <= 0.0) return std::nullopt;
    const QRectF t = target();
    const double s = t.width() / image_.width();
    // Continuous cell coordinates of the point, relative to the shown rectangle.
    const double cx = (xy.x() + grid_.range_m) / grid_.xy_resolution_m - cells_.left();
    const double cy = (xy.y() + grid_.range_m) / grid_.xy_resolution_m - cells_.top();
    return QPointF(t.left() + cx * s, t.bottom() - cy * s);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), palette::background());
    if (image_.isNull()) {
      p.drawText(rect(), Qt::AlignCenter, tr("no histogram"));
      return;
    }
    p.drawImage(target(), image_);
    p.setRenderHint(QPainter::Antialiasing);
    for (const auto& peak : peaks_) {
      const auto c = pos_of(peak.xy);
      if (!c) continue;
      p.setPen(QPen(peak.accepted ? palette::accepted_box() : palette::rejected_box(), 2.0));
      p.setBrush(Qt::NoBrush);
      p.drawEllipse(*c, 6.0, 6.0);
    }
    // The sensor at the origin.
    if (const auto o = pos_of({0.0, 0.0})) {
      p.setPen(QPen(palette::robot(), 2.0));
      p.drawLine(*o, *o + QPointF(12.0, 0.0));
    }
  }

 private:
  QImage image_;
  QRect cells_;
  HistogramGrid grid_;
  std::vector<PeakMarker> peaks_;
};

HistogramView::HistogramView(QWidget* parent) : QWidget(parent) {
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(2, 2, 2, 2);
  auto* row = new QHBoxLayout;
  max_box_ = new QCheckBox(tr("max over theta"), this);
  max_box_->setChecked(true);
  theta_slider_ = new QSlider(Qt::Horizontal, this);
  theta_slider_->setRange(-90, 89);
  theta_slider_->setEnabled(false);
  theta_slider_->setToolTip(tr("theta slice (degrees, long axis modulo 180)"));
  label_ = new QLabel(this);
  row->addWidget(max_box_);
  row->addWidget(theta_slider_, 1);
  row->addWidget(label_);
  column->addLayout(row);
  canvas_ = new HistogramCanvas(this);
  column->addWidget(canvas_, 1);
  connect(max_box_, &QCheckBox::toggled, this, [this](bool max) {
    theta_slider_->setEnabled(!max);
    set_theta(max ? std::nullopt : std::optional<double>(deg2rad(theta_slider_->value())));
  });
  connect(theta_slider_, &QSlider::valueChanged, this, [this](int deg) {
    if (!max_box_->isChecked()) set_theta(deg2rad(deg));
  });
  rebuild();
}

void HistogramView::set_histogram(std::shared_ptr<const PoseHistogram> histogram,
                                  std::vector<PeakMarker> peaks) {
  histogram_ = std::move(histogram);
  peaks_cache_ = std::move(peaks);
  rebuild();
}

void HistogramView::set_theta(std::optional<double> theta_rad) {
  theta_ = theta_rad;
  rebuild();
}

void HistogramView::rebuild() {
  label_->setText(theta_ ? tr("theta %1 deg").arg(rad2deg(normalize_axis(*theta_)), 0, 'f', 0)
                         : tr("max over theta"));
  if (!histogram_) {
    canvas_->set({}, {}, {}, {});
    return;
  }
  if (!isVisible()) {  // hidden (another tab): rebuild when shown
    dirty_ = true;
    return;
  }
  dirty_ = false;
  const HistogramSlice max_slice = histogram_->max_over_theta();
  // A reference, not a copy of the maximum slice (a full grid per frame while playing).
  HistogramSlice theta_slice;
  if (theta_) theta_slice = histogram_->at_theta(*theta_);
  const HistogramSlice& slice = theta_ ? theta_slice : max_slice;
  // The same cells and normalisation (the volume's maximum) for every slice, so slices
  // compare with each other.
  const QRect cells = filled_cell_rect(max_slice);
  canvas_->set(render_heat_map(slice, cells, max_slice.max_value()), cells, slice.grid,
               peaks_cache_);
}

void HistogramView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (dirty_) rebuild();
}

const QImage& HistogramView::heat_image() const { return canvas_->image(); }

std::optional<QPointF> HistogramView::widget_pos_of(const Eigen::Vector2d& sensor_xy) const {
  const auto p = canvas_->pos_of(sensor_xy);
  if (!p) return std::nullopt;
  return canvas_->mapTo(this, p->toPoint()) + (*p - p->toPoint());
}

}  // namespace parkmap
