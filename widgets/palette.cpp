#include "widgets/palette.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace parkmap::palette {

QColor cluster(int index) {
  // Tableau-10 style: distinct, readable on a light background.
  static const std::array<QColor, 10> kColors = {
      QColor(31, 119, 180),  QColor(255, 127, 14), QColor(44, 160, 44),   QColor(214, 39, 40),
      QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127),
      QColor(188, 189, 34),  QColor(23, 190, 207)};
  if (index < 0) return scan_points();
  return kColors[static_cast<size_t>(index) % kColors.size()];
}

QColor heat(double u) {
  // Stops of an inferno-like ramp, linearly interpolated.
  static const std::array<std::array<double, 3>, 6> kStops = {{{20, 11, 52},
                                                               {90, 20, 110},
                                                               {160, 40, 100},
                                                               {220, 80, 50},
                                                               {250, 160, 20},
                                                               {252, 240, 150}}};
  u = std::clamp(u, 0.0, 1.0) * static_cast<double>(kStops.size() - 1);
  const auto i = std::min(static_cast<size_t>(u), kStops.size() - 2);
  const double f = u - static_cast<double>(i);
  auto mix = [&](int k) {
    return static_cast<int>(std::lround(kStops[i][static_cast<size_t>(k)] * (1.0 - f) +
                                        kStops[i + 1][static_cast<size_t>(k)] * f));
  };
  return QColor(mix(0), mix(1), mix(2));
}

}  // namespace parkmap::palette
