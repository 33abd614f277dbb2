#include "app/studio/screenshot.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QSaveFile>
#include <QTimer>
#include <QWidget>
#include <iostream>

#include "app/studio/main_window.h"

namespace parkmap::studio {

bool wait_for_frame(MainWindow& window, int index, int timeout_ms, QString* error) {
  if (window.shown_frame() && window.shown_frame()->index == index) return true;
  QEventLoop loop;
  bool ok = false;
  const auto c1 = QObject::connect(&window, &MainWindow::frame_shown, &loop, [&](int i) {
    if (i == index) {
      ok = true;
      loop.quit();
    }
  });
  const auto c2 = QObject::connect(&window, &MainWindow::failed, &loop, [&](const QString& msg) {
    if (error) *error = msg;
    loop.quit();
  });
  QTimer::singleShot(timeout_ms, &loop, [&] {
    if (error && error->isEmpty())
      *error = QStringLiteral("timed out waiting for scan %1").arg(index);
    loop.quit();
  });
  loop.exec();
  QObject::disconnect(c1);
  QObject::disconnect(c2);
  return ok;
}

QImage grab_widget(QWidget& widget) {
  // Let pending paints (VTK renders inside the views' paint events) run before grabbing.
  for (int i = 0; i < 3; ++i) QCoreApplication::processEvents();
  return widget.grab().toImage();
}

bool save_png(const QImage& image, const QString& path, QString* error) {
  const QFileInfo info(path);
  if (!info.absoluteDir().exists() && !QDir().mkpath(info.absolutePath())) {
    if (error) *error = QStringLiteral("%1: cannot create the folder").arg(path);
    return false;
  }
  QSaveFile file(path);  // writes a temporary file next to `path`, renamed on commit
  if (!file.open(QIODevice::WriteOnly)) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, file.errorString());
    return false;
  }
  if (!image.save(&file, "PNG") || !file.commit()) {
    if (error) *error = QStringLiteral("%1: %2").arg(path, file.errorString());
    file.cancelWriting();
    return false;
  }
  return true;
}

int run_single_screenshot(MainWindow& window, const StudioOptions& options) {
  QString error;
  if (!wait_for_frame(window, 0, 120000, &error)) {
    std::cerr << "parkmap-studio: " << error.toStdString() << "\n";
    return kExitBadInput;
  }
  const int scans = window.shown_frame()->scan_count;
  const int wanted = options.frame.value_or(0);
  const int index = wanted == kLastFrame ? scans - 1 : wanted;
  if (index >= scans) {
    std::cerr << "parkmap-studio: --frame " << index << " is out of range: the log has " << scans
              << " scans (0.." << scans - 1 << ")\n";
    return kExitUsage;
  }
  if (index != 0) {
    window.request_fit();
    window.seek(index);
    if (!wait_for_frame(window, index, 120000, &error)) {
      std::cerr << "parkmap-studio: " << error.toStdString() << "\n";
      return kExitBadInput;
    }
  }
  // The reference map's comparison of the shown map arrives from its own thread.
  QElapsedTimer waited;
  waited.start();
  while (!window.reference_current() && waited.elapsed() < 60000)
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  if (options.fit_map) window.fit_to_map();
  const QImage image = grab_widget(window);
  if (!save_png(image, QString::fromStdString(options.screenshot), &error)) {
    std::cerr << "parkmap-studio: " << error.toStdString() << "\n";
    return kExitIo;
  }
  return kExitOk;
}

}  // namespace parkmap::studio
