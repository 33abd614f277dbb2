#include "widgets/histogram_volume_view.h"

#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <QTimer>
#include <array>

#include "widgets/heat_map.h"
#include "widgets/palette.h"

namespace parkmap {

namespace {
constexpr qint64 kMinRebuildMs = 250;
}

int add_histogram_volume(PolyBuilder& out, const PoseHistogram& h, double fraction) {
  const HistogramGrid& g = h.grid();
  const HistogramSlice max_slice = h.max_over_theta();
  const float vmax = max_slice.max_value();
  if (!(vmax > 0.0f)) return 0;
  const QRect cells = filled_cell_rect(max_slice, 0);
  const float threshold = static_cast<float>(fraction) * vmax;
  int added = 0;
  for (int it = 0; it < g.ntheta; ++it) {
    const double theta = g.theta(it);
    const HistogramSlice s = h.at_theta(theta);
    for (int iy = cells.top(); iy <= cells.bottom(); ++iy) {
      for (int ix = cells.left(); ix <= cells.right(); ++ix) {
        const float v = s.at(ix, iy);
        if (v < threshold) continue;
        out.add_point3({g.x(ix), g.y(iy), theta * kThetaHeightMPerRad}, palette::heat(v / vmax));
        ++added;
      }
    }
  }
  // Outline of the volume shown: the bottom and top rectangles and the vertical edges.
  const double x0 = g.x(cells.left()), x1 = g.x(cells.right()), y0 = g.y(cells.top()),
               y1 = g.y(cells.bottom());
  const double z0 = -0.5 * kPi * kThetaHeightMPerRad, z1 = -z0;
  const std::array<Eigen::Vector2d, 4> rect = {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0),
                                               Eigen::Vector2d(x1, y1), Eigen::Vector2d(x0, y1)};
  const QColor c = palette::robot();
  out.add_polyline(rect, c, true, z0);
  out.add_polyline(rect, c, true, z1);
  for (const auto& p : rect) {
    const std::array<Eigen::Vector3d, 2> edge = {Eigen::Vector3d(p.x(), p.y(), z0),
                                                 Eigen::Vector3d(p.x(), p.y(), z1)};
    out.add_line3(edge[0], edge[1], c);
  }
  return added;
}

HistogramVolumeView::HistogramVolumeView(QWidget* parent)
    : VtkView(parent), layer_(std::make_unique<SceneLayer>(LayerId::kHypotheses)) {
  layer_->set_point_size(3.0);
  layer_->set_line_width(1.0);
  renderer()->AddActor(layer_->actor());
  since_build_.start();
}

HistogramVolumeView::~HistogramVolumeView() = default;

void HistogramVolumeView::set_histogram(std::shared_ptr<const PoseHistogram> histogram) {
  histogram_ = std::move(histogram);
  if (!isVisible()) {
    dirty_ = true;
    return;
  }
  if (since_build_.elapsed() < kMinRebuildMs) {
    if (!dirty_) QTimer::singleShot(kMinRebuildMs, this, [this] { rebuild(); });
    dirty_ = true;
    return;
  }
  rebuild();
}

void HistogramVolumeView::showEvent(QShowEvent* event) {
  VtkView::showEvent(event);
  if (dirty_) rebuild();
}

void HistogramVolumeView::rebuild() {
  dirty_ = false;
  since_build_.restart();
  PolyBuilder b;
  shown_cells_ = histogram_ ? add_histogram_volume(b, *histogram_) : 0;
  layer_->set_data(b.build());
  if (!framed_ && shown_cells_ > 0) {
    // Frame the first volume; afterwards the user's camera is kept.
    double bounds[6];
    layer_->data()->GetBounds(bounds);
    fit_world_rect({bounds[0], bounds[2]}, {bounds[1], bounds[3]}, 0.1);
    set_camera_mode(CameraMode::kOrbit3D);
    framed_ = true;
  }
  request_render();
}

}  // namespace parkmap
