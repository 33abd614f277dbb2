#include "app/studio/studio_app.h"

#include <QApplication>
#include <filesystem>
#include <iostream>

#include "app/studio/demo_log.h"
#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/screenshot_set.h"
#include "core/io/diagnostic.h"
#include "core/io/params_json.h"
#include "widgets/playback_bar.h"

namespace parkmap::studio {

int run_studio(const StudioOptions& options, const std::string& app_dir) {
  std::string log = options.log;
  const bool demo = log.empty() && options.port.empty();
  if (demo) {
    log = find_demo_log(app_dir);
    if (log.empty()) {
      std::cerr << "parkmap-studio: the bundled demo log (demo.log.gz) was not found; give a "
                   "log: parkmap-studio LOG\n";
      if (options.headless()) return kExitIo;
    }
  } else if (!log.empty() && !std::filesystem::exists(log)) {
    std::cerr << "parkmap-studio: " << log << ": no such file\n";
    return kExitIo;
  }

  // --params: checked before the window exists so a headless run fails with the right code
  // (2 bad content naming the file and key, 3 unreadable); the window shows it in a box.
  QString params_error;
  int params_code = kExitOk;
  if (!options.params.empty()) {
    try {
      (void)load_params_file(options.params);
    } catch (const InputError& e) {
      params_error = QString::fromStdString(e.what());
      params_code = kExitBadInput;
    } catch (const std::exception& e) {
      params_error = QString::fromStdString(e.what());
      params_code = kExitIo;
    }
    if (params_code != kExitOk && options.headless()) {
      std::cerr << "parkmap-studio: --params: " << params_error.toStdString() << "\n";
      return params_code;
    }
  }

  MainWindow window(/*persist_settings=*/!options.headless());
  if (options.layers) window.apply_layers(*options.layers);
  // Parameters before the log, so the log's first run uses them.
  if (!options.params.empty() && params_code == kExitOk) {
    window.load_params(QString::fromStdString(options.params), &params_error);
  }
  if (options.headless()) {
    window.resize(options.size);
  }
  window.show();
  if (!params_error.isEmpty()) {
    window.show_warning(QObject::tr("Parameters"),
                        QObject::tr("%1\nStarting with the default parameters.").arg(params_error));
  }
  if (!log.empty()) window.open_log(QString::fromStdString(log));
  QString reference_error;
  if (!options.reference_map.empty() &&
      !window.open_reference_map(QString::fromStdString(options.reference_map), &reference_error) &&
      options.headless()) {
    std::cerr << "parkmap-studio: --reference-map: " << reference_error.toStdString() << "\n";
    return kExitBadInput;
  }
  if (!options.port.empty()) {
    SerialSettings live;
    live.port = QString::fromStdString(options.port);
    live.baud = options.baud;
    live.odometry_udp_port = options.odom_udp_port;
    window.connect_live(live);
  }

  if (!options.screenshot.empty()) return run_single_screenshot(window, options);
  if (!options.screenshots_dir.empty()) return run_screenshot_set(window, options);
  if (options.frame) window.seek(*options.frame == kLastFrame ? 1 << 30 : *options.frame);
  if (options.loop) window.playback_bar()->set_loop(true);
  if (options.play || (demo && !log.empty())) window.play();  // no arguments: play the demo
  return QApplication::exec();
}

}  // namespace parkmap::studio
