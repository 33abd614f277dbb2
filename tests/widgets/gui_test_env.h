#pragma once
// Shared set-up for GUI tests (widgets and studio): one QApplication per test executable,
// created on first use with the surface format VTK needs. GUI tests need an X display (the
// suite runs under xvfb-run, PLATFORM.md); without one they skip with a clear message.
#include <gtest/gtest.h>

#include <QApplication>
#include <QColor>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QImage>
#include <cmath>
#include <cstdlib>

#include "widgets/vtk_view.h"

namespace parkmap::test {

inline bool have_display() {
  const char* d = std::getenv("DISPLAY");
  return d != nullptr && *d != '\0';
}

inline QApplication& gui_app() {
  static int argc = 1;
  static char name[] = "parkmap-gui-tests";
  static char* argv[] = {name, nullptr};
  // Deliberately never destroyed: destroying it from a static destructor at exit runs Qt's
  // post routines after Qt's own statics are gone (crash); the process ends right after.
  static QApplication* app = [] {
    VtkView::install_default_surface_format();
    return new QApplication(argc, argv);
  }();
  return *app;
}

// Processes Qt events until pred() holds or timeout_s has passed; returns pred().
template <class Pred>
bool wait_until(Pred pred, double timeout_s) {
  QElapsedTimer t;
  t.start();
  while (!pred() && t.elapsed() < timeout_s * 1000.0) {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return pred();
}

#define PARKMAP_REQUIRE_DISPLAY()                                                            \
  do {                                                                                       \
    if (!::parkmap::test::have_display())                                                    \
      GTEST_SKIP() << "DISPLAY is not set: GUI tests need an X server (run under xvfb-run)"; \
    ::parkmap::test::gui_app();                                                              \
  } while (0)

// Euclidean RGB distance between two colours.
inline double color_distance(const QColor& a, const QColor& b) {
  const double dr = a.red() - b.red(), dg = a.green() - b.green(), db = a.blue() - b.blue();
  return std::sqrt(dr * dr + dg * dg + db * db);
}

// Number of pixels within `tol` of colour `c` in the square of half-size `r` around (x, y).
inline int count_color_near(const QImage& img, QPointF at, int r, const QColor& c,
                            double tol = 40.0) {
  int n = 0;
  const int cx = static_cast<int>(std::lround(at.x())), cy = static_cast<int>(std::lround(at.y()));
  for (int y = cy - r; y <= cy + r; ++y) {
    for (int x = cx - r; x <= cx + r; ++x) {
      if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) continue;
      if (color_distance(img.pixelColor(x, y), c) <= tol) ++n;
    }
  }
  return n;
}

// Pixels of colour `c` (within `tol`) in the whole image.
inline int count_color(const QImage& img, const QColor& c, double tol = 40.0) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y) {
    for (int x = 0; x < img.width(); ++x) {
      if (color_distance(img.pixelColor(x, y), c) <= tol) ++n;
    }
  }
  return n;
}

}  // namespace parkmap::test
