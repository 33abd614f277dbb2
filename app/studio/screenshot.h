#pragma once
// Headless screenshots of the real window (under Xvfb): wait until a scan is on screen, grab
// the window (VTK views included) and write PNGs atomically.
#include <QImage>
#include <QString>

#include "app/studio/studio_options.h"

class QWidget;

namespace parkmap::studio {

class MainWindow;

// Runs the event loop until `window` shows scan `index` (or `timeout_ms` passes); false on
// timeout or when the worker reports a failure (its message in `error`).
bool wait_for_frame(MainWindow& window, int index, int timeout_ms, QString* error);

// Renders `widget` as it is on screen, OpenGL children included.
QImage grab_widget(QWidget& widget);

// Writes `image` as PNG through a temporary file in the same folder and a rename; a failure
// leaves an old file intact and fills `error`.
bool save_png(const QImage& image, const QString& path, QString* error);

// --frame K --screenshot OUT: shows scan K of the open log and writes one PNG. Exit code.
int run_single_screenshot(MainWindow& window, const StudioOptions& options);

}  // namespace parkmap::studio
