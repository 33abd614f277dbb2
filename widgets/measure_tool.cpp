#include "widgets/measure_tool.h"

#include <QObject>
#include <cmath>

#include "core/geometry/angle.h"
#include "widgets/palette.h"

namespace parkmap {

bool MeasureTool::click(const Eigen::Vector2d& world) {
  if (!a_ || b_) {
    a_ = world;
    b_.reset();
    return false;
  }
  b_ = world;
  return true;
}

void MeasureTool::clear() {
  a_.reset();
  b_.reset();
}

double MeasureTool::distance_m() const { return complete() ? (*b_ - *a_).norm() : 0.0; }

double MeasureTool::bearing_deg() const {
  if (!complete()) return 0.0;
  const Eigen::Vector2d d = *b_ - *a_;
  return rad2deg(normalize_angle(std::atan2(d.y(), d.x())));
}

QString MeasureTool::describe() const {
  if (!a_) return QObject::tr("measure: click the first point");
  if (!b_) return QObject::tr("measure: click the second point");
  return QObject::tr("%1 m, bearing %2 deg")
      .arg(distance_m(), 0, 'f', 2)
      .arg(bearing_deg(), 0, 'f', 1);
}

void MeasureTool::build(PolyBuilder& out, double z) const {
  const QColor c = palette::measure();
  auto cross = [&](const Eigen::Vector2d& p) {
    out.add_line(p + Eigen::Vector2d(-0.3, -0.3), p + Eigen::Vector2d(0.3, 0.3), c, z);
    out.add_line(p + Eigen::Vector2d(-0.3, 0.3), p + Eigen::Vector2d(0.3, -0.3), c, z);
  };
  if (a_) cross(*a_);
  if (b_) {
    cross(*b_);
    out.add_line(*a_, *b_, c, z);
  }
}

}  // namespace parkmap
