#include "app/studio/studio_app.h"

#include <QApplication>
#include <filesystem>
#include <iostream>

#include "app/studio/demo_log.h"
#include "app/studio/main_window.h"
#include "app/studio/screenshot.h"
#include "app/studio/screenshot_set.h"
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

  MainWindow window(/*persist_settings=*/!options.headless());
  if (options.layers) window.apply_layers(*options.layers);
  if (options.headless()) {
    window.resize(options.size);
  }
  window.show();
  if (!log.empty()) window.open_log(QString::fromStdString(log));

  if (!options.screenshot.empty()) return run_single_screenshot(window, options);
  if (!options.screenshots_dir.empty()) return run_screenshot_set(window, options);
  if (options.frame) window.seek(*options.frame == kLastFrame ? 1 << 30 : *options.frame);
  if (options.loop) window.playback_bar()->set_loop(true);
  if (options.play || (demo && !log.empty())) window.play();  // no arguments: play the demo
  return QApplication::exec();
}

}  // namespace parkmap::studio
