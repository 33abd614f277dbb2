#include "core/scan/line_fit.h"

#include <cmath>

namespace parkmap {

LineFit fit_line(std::span<const Eigen::Vector2d> points) {
  LineFit fit;
  const auto n = static_cast<double>(points.size());
  if (points.empty()) return fit;
  for (const auto& p : points) fit.centroid += p;
  fit.centroid /= n;
  if (points.size() < 2) return fit;
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - fit.centroid;
    sxx += d.x() * d.x();
    syy += d.y() * d.y();
    sxy += d.x() * d.y();
  }
  // The principal axis of the scatter matrix: angle = atan2(2 sxy, sxx - syy) / 2 (closed form
  // of the 2x2 eigenvector, exact and branch-free).
  const double phi = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  fit.direction = {std::cos(phi), std::sin(phi)};
  const Eigen::Vector2d normal(-fit.direction.y(), fit.direction.x());
  double sum2 = 0.0;
  for (const auto& p : points) {
    const double r = std::abs(normal.dot(p - fit.centroid));
    fit.max_residual_m = std::max(fit.max_residual_m, r);
    sum2 += r * r;
  }
  fit.rms_residual_m = std::sqrt(sum2 / n);
  return fit;
}

ChordDeviation max_chord_deviation(std::span<const Eigen::Vector2d> points, int first, int last) {
  ChordDeviation best{first, 0.0};
  const Eigen::Vector2d a = points[static_cast<size_t>(first)];
  const Eigen::Vector2d ab = points[static_cast<size_t>(last)] - a;
  const double len = ab.norm();
  for (int i = first + 1; i < last; ++i) {
    const Eigen::Vector2d ap = points[static_cast<size_t>(i)] - a;
    // Distance to the chord's line; a degenerate chord (closed loop) falls back to the radius.
    const double d = len > 1e-12 ? std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / len : ap.norm();
    if (d > best.distance_m) best = {i, d};
  }
  return best;
}

}  // namespace parkmap
