#include "widgets/palette.h"

#include <array>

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

}  // namespace parkmap::palette
